#include "api/requests.h"

#include "api/contact_set.h"
#include "api/output.h"
#include "api/search.h"
#include "api/verification.h"

#include <holdfast/element_ids.h>
#include <holdfast/model_io.h>
#include <holdfast/parallel.h>
#include <holdfast/result_json.h>
#include <registry.h>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

namespace holdfast::api {
namespace {

CaseSettings contact_case(const Request& request, const std::string& command) {
  Request rest = request;
  const CaseSettings settings = CaseSettings::take(rest, /*search=*/false);
  if (!rest.empty()) {
    std::vector<std::string> names;
    for (const auto& setting : CaseSettings::contact_declaration().settings()) names.push_back("--" + setting.name);
    throw std::invalid_argument("--" + rest.begin()->first + " does not apply to " + command + " (its settings: " +
                                join_alternatives(names, "and") + ")");
  }
  return settings;
}

Evaluation evaluated(ContactSet set) {
  const Quality quality = Evaluator(set.table, set.settings.kernel).evaluate(set.all(), set.settings.quality);
  return {std::move(set), quality};
}

}  // namespace

ModelSource load_model_source(const std::string& path, int refine, const std::string& flag) {
  if (refine < 0 || refine > 12) {
    throw std::invalid_argument(flag + " must be from 0 to 12, got " + std::to_string(refine));
  }
  Model model = load_model(path);
  // Refinement multiplies elements by 2 (2D) or 4 (3D) per level; refuse what cannot fit. A 3D
  // model with its wrench table takes about 600 bytes per triangle (3.1 million: 1.9 GB).
  const double factor = std::pow(model.dimension() == 2 ? 2.0 : 4.0, refine);
  if (model.element_count() * factor > 1e7) {
    throw std::invalid_argument(fmt::format("{}: {} {} would make {:.3g} elements (at most 1e7)", path, flag, refine,
                                            model.element_count() * factor));
  }
  // Unrefined, the model as loaded is kept, not copied: a copy of a scan is hundreds of MB.
  if (refine == 0) return {std::make_shared<const Model>(std::move(model)), path, refine};
  return {std::make_shared<const Model>(holdfast::refine(model, refine)), path, refine};
}

ModelSource model_source(Model model, std::string name) {
  return {std::make_shared<const Model>(std::move(model)), std::move(name), 0};
}

nlohmann::json info(const ModelSource& source) {
  nlohmann::json json = model_json(*source.model, source.refine);
  json["model"] = source.name;
  return json;
}

EvaluationCase evaluation_case(const ModelSource& source, const Request& request) {
  EvaluationCase evaluation;
  evaluation.source = source;
  evaluation.settings = contact_case(request, "evaluate");
  evaluation.source.model = evaluation.settings.surface(source.model);
  const Model& model = *evaluation.source.model;
  evaluation.contact = evaluation.settings.contact(model);
  evaluation.frame = torque_frame(model, evaluation.contact);
  // The table's checks of the settings alone (a task too large to compute with, ...) before any set
  // is read; the wrenches' own size is checked on the elements the sets use (element_table).
  WrenchTable({}, model.dimension(), evaluation.contact, evaluation.frame);
  return evaluation;
}

std::shared_ptr<const WrenchTable> EvaluationCase::element_table(const std::vector<std::vector<int>>& sets) const {
  const Model& model = *source.model;
  std::vector<char> used(static_cast<std::size_t>(model.element_count()), 0);
  for (const auto& set : sets) {
    for (int id : set) used[id] = 1;
  }
  std::vector<int> elements;
  for (int e = 0; e < model.element_count(); ++e) {
    if (used[e]) elements.push_back(e);
  }
  return std::make_shared<const WrenchTable>(WrenchTable::of_elements(model, elements, contact, frame));
}

Evaluation evaluation_of_elements(const ModelSource& source, const std::vector<int>& elements, const Request& request) {
  return evaluated(element_set(source, contact_case(request, "evaluate"), elements));
}

Evaluation evaluation_of_contacts(const ModelSource& source, const std::vector<Contact>& contacts,
                                  const Request& request, const std::string& contacts_file) {
  return evaluated(pose_set(source, contact_case(request, "evaluate"), contacts, contacts_file));
}

nlohmann::json evaluate(const ModelSource& source, const std::vector<int>& elements, const Request& request) {
  const Evaluation evaluation = evaluation_of_elements(source, elements, request);
  return evaluation_json(evaluation.set, evaluation.quality);
}

nlohmann::json evaluate_contacts(const ModelSource& source, const std::vector<Contact>& contacts,
                                 const Request& request, const std::string& contacts_file) {
  const Evaluation evaluation = evaluation_of_contacts(source, contacts, request, contacts_file);
  return evaluation_json(evaluation.set, evaluation.quality);
}

nlohmann::json check(const ModelSource& source, const std::vector<int>& elements, const Request& request) {
  Request rest = request;
  std::optional<double> given_q1;
  if (const auto it = rest.find("q1"); it != rest.end()) {
    // As the command line reads --q1: a decimal number, checked by check_set.
    const std::string text = it->second;
    char* end = nullptr;
    given_q1 = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || text.find_first_of("xX") != std::string::npos) {
      throw std::invalid_argument("--q1: '" + text + "' is not a decimal number");
    }
    rest.erase(it);
  }
  const ContactSet set = element_set(source, contact_case(rest, "check"), elements);
  return set_check_json(set, check_set(set, given_q1));
}

std::vector<Quality> evaluate_many(const EvaluationCase& evaluation, const std::vector<std::vector<int>>& sets,
                                   QualityParts parts, int threads, const std::atomic<bool>* cancel) {
  const Model& model = *evaluation.source.model;
  for (std::size_t i = 0; i < sets.size(); ++i) {  // named by index: which of thousands of sets is wrong
    check_element_ids(sets[i], model, evaluation.source.refine, "sets[" + std::to_string(i) + "]");
  }
  return evaluate_many(Evaluator(evaluation.element_table(sets), evaluation.settings.kernel), sets, parts, threads,
                       cancel);
}

std::vector<Quality> evaluate_many(const Evaluator& evaluator, const std::vector<std::vector<int>>& sets,
                                   QualityParts parts, int threads, const std::atomic<bool>* cancel) {
  std::vector<Quality> qualities(sets.size());
  RunSettings run;
  run.threads = threads;
  run.validate();
  parallel_for(sets.size(), run.thread_count(), [&](std::size_t i) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
    qualities[i] = evaluator.evaluate(sets[i], parts);
  });
  return qualities;
}

nlohmann::json search(const ModelSource& source, const Request& request, const RunCallbacks& callbacks) {
  return run_search(source, parse_search_request(request), callbacks).json();
}

std::vector<Setting> every_setting() {
  std::vector<Setting> every = CaseSettings::settings();
  for (const auto& declared : {RunSettings::declaration().settings(), Termination::declaration().settings()}) {
    every.insert(every.end(), declared.begin(), declared.end());
  }
  for (const auto& entry : solver_registry()) every.insert(every.end(), entry.settings.begin(), entry.settings.end());
  return every;
}

nlohmann::json solvers() {
  nlohmann::json solvers = nlohmann::json::array();
  for (const auto& entry : solver_registry()) {
    nlohmann::json settings = nlohmann::json::array();
    for (const auto& setting : entry.settings) settings.push_back(setting_json(setting));
    std::vector<std::string> limits;
    for (const Limit limit : entry.honoured_limits()) limits.push_back(limit_names().to_string(limit));
    solvers.push_back({{"id", entry.id},
                       {"summary", entry.summary},
                       {"deterministic", entry.deterministic},
                       {"limits", limits},
                       {"settings", settings}});
  }
  const auto listed = [](const std::vector<Setting>& declared) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& setting : declared) list.push_back(setting_json(setting));
    return list;
  };
  return {{"solvers", solvers},
          {"run_settings", listed(RunSettings::declaration().settings())},
          {"case_settings", listed(CaseSettings::settings())},
          {"limit_settings", listed(Termination::declaration().settings())},
          {"version", HOLDFAST_VERSION}};
}

}  // namespace holdfast::api
