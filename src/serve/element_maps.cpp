#include "serve/element_maps.h"

#include <holdfast/element_graph.h>
#include <holdfast/problem.h>
#include <holdfast/support_bound.h>
#include <holdfast/sampling.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace holdfast::serve {
namespace {

void check_element(const Model& model, int element, const std::string& flag) {
  if (element < 0 || element >= model.element_count()) {
    throw std::invalid_argument("--" + flag + " " + std::to_string(element) + " is not an element (the model has " +
                                std::to_string(model.element_count()) + ", numbered from 0)");
  }
}

ElementGraph graph(const Model& model, const std::string& neighborhood, const std::string& distance) {
  return ElementGraph(model, neighborhood_from_string(neighborhood), distance_kind_from_string(distance));
}

}  // namespace

nlohmann::json distance_map(const Model& model, int from, const std::string& neighborhood,
                            const std::string& distance) {
  check_element(model, from, "from");
  const auto distances = graph(model, neighborhood, distance).distances_from(from);
  nlohmann::json values = nlohmann::json::array();
  for (double value : distances) values.push_back(std::isfinite(value) ? nlohmann::json(value) : nlohmann::json());
  return {{"from", from}, {"neighborhood", neighborhood}, {"distance", distance}, {"distances", values}};
}

nlohmann::json sampling_order(const Model& model, std::optional<int> given_start, const std::string& neighborhood,
                              const std::string& distance) {
  std::vector<int> all(model.element_count());
  std::iota(all.begin(), all.end(), 0);
  const int start = given_start ? *given_start : closest_element(model, all, model.centroid());
  check_element(model, start, "start");
  const auto order = farthest_point_order(graph(model, neighborhood, distance), all, start);
  std::vector<int> rank(model.element_count(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
  return {{"start", start}, {"neighborhood", neighborhood}, {"distance", distance}, {"order", order}, {"rank", rank}};
}

nlohmann::json contribution_map(const api::ModelSource& source, const std::vector<int>& elements,
                                const api::Request& request, const std::atomic<bool>* cancel) {
  const int n = source.model->element_count();
  for (int id : elements) check_element(*source.model, id, "elements");
  std::vector<int> set = elements;
  std::sort(set.begin(), set.end());
  if (std::adjacent_find(set.begin(), set.end()) != set.end()) {
    throw std::invalid_argument("--elements: an element is listed twice");
  }
  const auto evaluation = api::evaluation_case(source, request);
  const Model& model = *evaluation.source.model;
  const auto table =
      std::make_shared<const WrenchTable>(element_contacts(model), model.dimension(), evaluation.contact, evaluation.frame);
  const Evaluator evaluator(table, evaluation.settings.kernel);
  Directions critical;
  const Quality base = evaluator.evaluate(set, QualityParts::ball_only, &critical);

  // An element whose support along one of the set's critical directions u stays within the set's
  // changes nothing: signed Q1 = min over u of h(u), h(u) is then the set's own, and adding an
  // element never lowers it (support_bound.h). So only the others are evaluated: on a scan of a
  // million triangles a few thousand sets instead of a million. The bound is widened for rounding
  // as a search's is; a set short of force closure ranks by L1's signed Q1 under either norm.
  SupportBounds bounds(*table);
  bounds.set_directions(critical);
  Eigen::MatrixXd member_supports;
  bounds.contact_supports(set, member_supports);
  const ForceNorm norm = base.force_closure ? evaluation.contact.force_norm : ForceNorm::l1;
  const double unchanged = base.signed_q1 + kBoundMargin * table->scale();
  std::vector<double> contribution(n, 0.0);
  std::vector<int> evaluated;  // the elements whose set is evaluated, in id order
  std::vector<std::vector<int>> sets;
  Eigen::VectorXd added;
  for (int e = 0; e < n; ++e) {
    const bool member = std::binary_search(set.begin(), set.end(), e);
    if (!member && !critical.empty()) {
      bounds.contact_supports(e, added);
      if (support_bound(member_supports, -1, &added, norm) <= unchanged) continue;
    }
    std::vector<int> changed = set;
    const auto it = std::lower_bound(changed.begin(), changed.end(), e);
    if (member) {
      changed.erase(it);
    } else {
      changed.insert(it, e);
    }
    evaluated.push_back(e);
    sets.push_back(std::move(changed));
  }
  const auto qualities = api::evaluate_many(evaluator, sets, QualityParts::ball_only, 0, cancel);
  if (cancel && cancel->load()) throw std::runtime_error("the server is stopping");
  for (std::size_t i = 0; i < evaluated.size(); ++i) {
    const int e = evaluated[i];
    const bool member = std::binary_search(set.begin(), set.end(), e);
    contribution[e] = member ? base.signed_q1 - qualities[i].signed_q1 : qualities[i].signed_q1 - base.signed_q1;
  }
  return {{"signed_q1", base.signed_q1}, {"q1", base.q1}, {"elements", set}, {"contribution", contribution}};
}

}  // namespace holdfast::serve
