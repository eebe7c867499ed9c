#include "holdfast/problem.h"

#include "holdfast/task_factor.h"

#include "holdfast/linf_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace holdfast {
namespace {

std::shared_ptr<const WrenchTable> element_wrenches(const Model& model, const ContactSettings& contact) {
  contact.validate();
  return std::make_shared<const WrenchTable>(element_contacts(model), model.dimension(), contact,
                                             torque_frame(model, contact));
}

// Host element, then point, then normal: an order that does not depend on how a caller lists
// the contacts, and that puts element centres in ascending element order (as Evaluator does).
bool canonically_before(const Contact& a, const Contact& b) {
  if (a.element != b.element) return a.element < b.element;
  for (int i = 0; i < 3; ++i) {
    if (a.point[i] != b.point[i]) return a.point[i] < b.point[i];
  }
  for (int i = 0; i < 3; ++i) {
    if (a.normal[i] != b.normal[i]) return a.normal[i] < b.normal[i];
  }
  return false;
}

// The cone-edge wrenches of `contacts`, side by side, computed as WrenchTable computes them (so
// that a centre gives the same columns bit for bit), for these contacts only.
void contact_wrenches(const std::vector<const Contact*>& contacts, int dimension, const ContactSettings& settings,
                      const TorqueFrame& frame, Eigen::MatrixXd& out) {
  const Eigen::Index rows = dimension == 2 ? 3 : 6;
  Eigen::Index column = 0;
  for (const Contact* contact : contacts) {
    const Eigen::Matrix3Xd edges = cone_edges(contact->normal, dimension, settings);
    if (column == 0) out.resize(rows, static_cast<Eigen::Index>(contacts.size()) * edges.cols());
    for (Eigen::Index j = 0; j < edges.cols(); ++j) {
      out.col(column++) = wrench(edges.col(j), contact->point, dimension, frame);
    }
  }
  if (contacts.empty()) out.resize(rows, 0);
}

}  // namespace

const NameTable<NonClosureRanking>& nonclosure_ranking_names() {
  static const NameTable<NonClosureRanking> names(
      "ranking of non-closure sets", {{NonClosureRanking::signed_q1, "signed-q1"}, {NonClosureRanking::zero, "zero"}});
  return names;
}

std::string to_string(NonClosureRanking ranking) { return nonclosure_ranking_names().to_string(ranking); }
NonClosureRanking nonclosure_ranking_from_string(const std::string& name) {
  return nonclosure_ranking_names().from_string(name);
}

bool is_better(const Score& a, const Score& b) {
  if (a.resists != b.resists) return a.resists;
  return a.value - b.value > kQualityTolerance * std::max(std::abs(a.value), std::abs(b.value));
}

Problem::Problem(std::shared_ptr<const Model> model, const ContactSettings& contact, int points, Measure measure,
                 std::vector<int> candidates, NonClosureRanking ranking, Kernel kernel, QualityParts reported)
    : model_(std::move(model)),
      wrenches_(element_wrenches(*model_, contact)),
      evaluator_(wrenches_, kernel),
      points_(points),
      measure_(measure),
      candidates_(std::move(candidates)),
      all_candidates_(candidates_.empty()),
      ranking_(ranking),
      reported_(reported) {
  if (measure_ == Measure::q2 && reported_ == QualityParts::ball_only) {
    throw std::invalid_argument("--measure q2 maximises the volume, which --quality q1 leaves out: give --quality all");
  }
  if (measure_ == Measure::task && wrenches_->tasks().cols() == 0) {
    throw std::invalid_argument("--measure task maximises the task factor: give --task FILE or --gravity X,Y,Z");
  }
  const int n = model_->element_count();
  if (all_candidates_) {
    candidates_.resize(n);
    std::iota(candidates_.begin(), candidates_.end(), 0);
  }
  std::vector<bool> seen(n, false);
  for (int id : candidates_) {
    if (id < 0 || id >= n) {
      throw std::invalid_argument("candidate element " + std::to_string(id) + " is out of range (the model has " +
                                  std::to_string(n) + " elements, ids 0 to " + std::to_string(n - 1) + ")");
    }
    if (seen[id]) throw std::invalid_argument("candidate element " + std::to_string(id) + " is repeated");
    seen[id] = true;
  }
  if (points_ < 1) throw std::invalid_argument("the number of points must be >= 1, got " + std::to_string(points_));
  if (measure_ == Measure::q2 && force_norm() == ForceNorm::linf &&
      sum_point_count(points_, wrenches_->edges_per_contact()) > kMaxSumPoints) {
    throw std::invalid_argument("--measure q2 with --force-norm linf: " + std::to_string(points_) + " contacts of " +
                                std::to_string(wrenches_->edges_per_contact()) + " cone edges make more than " +
                                std::to_string(kMaxSumPoints) + " sums, the most whose hull (and volume) is built");
  }
  if (points_ > static_cast<int>(candidates_.size())) {
    throw std::invalid_argument("cannot choose " + std::to_string(points_) + " points from " +
                                std::to_string(candidates_.size()) + " candidate elements");
  }
}

Quality Problem::evaluate(const std::vector<int>& elements, Directions* directions, long long* count) const {
  if (count) ++*count;
  try {
    return evaluator_.evaluate(elements, measure_ == Measure::q2 ? QualityParts::all : QualityParts::ball_only,
                               directions);
  } catch (const UnevaluableSet&) {
    return unevaluable(directions);
  }
}

Quality Problem::evaluate_contacts(const std::vector<Contact>& contacts, Directions* directions,
                                   long long* count) const {
  if (count) ++*count;
  contact_evaluations_.fetch_add(1, std::memory_order_relaxed);
  try {
    return contact_quality(contacts, measure_ == Measure::q2 ? QualityParts::all : QualityParts::ball_only,
                           directions);
  } catch (const UnevaluableSet&) {
    return unevaluable(directions);
  }
}

Quality Problem::unevaluable(Directions* directions) const {
  unevaluable_.fetch_add(1, std::memory_order_relaxed);
  if (directions) directions->clear();  // no bound to prune with
  // Signed Q1 0, not force closure: above every set that is not force closure (the set is, by
  // L1's verdict), so a search climbing out of those goes on climbing, and below every set that
  // resists, so it is never chosen over one whose quality is known.
  return Quality{};
}

Quality Problem::report_contacts(const std::vector<Contact>& contacts) const {
  return contact_quality(contacts, reported_, nullptr);
}

Quality Problem::contact_quality(const std::vector<Contact>& contacts, QualityParts parts,
                                 Directions* directions) const {
  thread_local std::vector<const Contact*> ordered;
  thread_local Eigen::MatrixXd buffer;
  ordered.clear();
  for (const auto& contact : contacts) ordered.push_back(&contact);
  std::sort(ordered.begin(), ordered.end(),
            [](const Contact* a, const Contact* b) { return canonically_before(*a, *b); });
  contact_wrenches(ordered, model_->dimension(), contact_settings(), frame(), buffer);
  const int edges = contacts.empty() ? 0 : static_cast<int>(buffer.cols() / static_cast<Eigen::Index>(contacts.size()));
  Quality quality = compute_quality(buffer, force_norm(), edges, parts, kernel(), directions);
  add_task_factor(quality, buffer, force_norm(), edges, wrenches_->tasks(), kernel());
  return quality;
}

bool Problem::may_beat(double signed_q1_bound, const Score& current) const {
  if (measure_ != Measure::q1) return true;
  // The kernel's Q1 of a set may exceed a bound from the same wrenches by rounding: a margin
  // well above it keeps every set the plain search would keep.
  const double margin = kBoundMargin * wrenches_->scale();
  const double bound = signed_q1_bound + margin;
  // Force closure needs a positive signed Q1, and beats any set that is not force closure.
  if (!current.resists && bound > 0.0) return true;
  if (!current.resists && ranking_ == NonClosureRanking::zero) return false;
  return bound - current.value > kQualityTolerance * std::abs(current.value);
}

bool Problem::may_reach(double signed_q1_bound, const Score& best) const {
  if (measure_ != Measure::q1) return true;
  const double bound = signed_q1_bound + kBoundMargin * wrenches_->scale();
  if (!best.resists && (bound > 0.0 || ranking_ == NonClosureRanking::zero)) return true;
  // is_better(best, set) needs best - set > tolerance * max(|best|, |set|); twice the tolerance
  // covers the larger magnitude of a set below a negative best.
  return best.value - bound <= 2.0 * kQualityTolerance * std::abs(best.value);
}

double Problem::value_bound(double signed_q1_bound) const {
  const double bound = signed_q1_bound + kBoundMargin * wrenches_->scale();
  return ranking_ == NonClosureRanking::zero ? std::max(bound, 0.0) : bound;
}

Score Problem::score(const Quality& quality) const {
  // The task factor: a set that resists every task wrench (factor > 0) beats one that does not,
  // force closure or not; those rank as by Q1 (the l1 signed Q1), so the search can climb.
  if (measure_ == Measure::task) {
    const double factor = quality.task_factor.value_or(0.0);
    if (factor > 0.0) return {true, factor};
    return {false, ranking_ == NonClosureRanking::signed_q1 ? quality.signed_q1 : 0.0};
  }
  if (quality.force_closure) return {true, measure_ == Measure::q1 ? quality.q1 : quality.q2};
  return {false, ranking_ == NonClosureRanking::signed_q1 ? quality.signed_q1 : 0.0};
}

}  // namespace holdfast
