#include "polish/polish.h"

#include "polish/surface_walk.h"
#include "registry.h"


#include <holdfast/result_json.h>

#include <nlopt.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace holdfast {
namespace {

constexpr const char* kInitSwap = "swap";

// Each algorithm once: its name (--polish-algorithm) and the NLopt algorithm it runs.
struct AlgorithmEntry {
  PolishAlgorithm value;
  const char* name;
  nlopt::algorithm nlopt;
};
constexpr AlgorithmEntry kAlgorithms[] = {
    {PolishAlgorithm::bobyqa, "bobyqa", nlopt::LN_BOBYQA},
    {PolishAlgorithm::cobyla, "cobyla", nlopt::LN_COBYLA},
    {PolishAlgorithm::nelder_mead, "nelder-mead", nlopt::LN_NELDERMEAD},
    {PolishAlgorithm::sbplx, "sbplx", nlopt::LN_SBPLX},
    {PolishAlgorithm::direct, "direct", nlopt::GN_DIRECT_L},
};

nlopt::algorithm nlopt_algorithm(PolishAlgorithm algorithm) {
  for (const auto& entry : kAlgorithms) {
    if (entry.value == algorithm) return entry.nlopt;
  }
  return nlopt::LN_BOBYQA;  // not reached: every value has an entry
}

[[noreturn]] void refuse_init(const std::string& value, const std::string& why) {
  throw std::invalid_argument("--init: '" + value + "' is not valid (expected swap or element ids like 3,17,42" +
                              (why.empty() ? "" : "; " + why) + ")");
}

// The start's contacts, or its elements' centres; each must name an element of the model.
std::vector<Contact> start_contacts(const Problem& problem, const Result& start) {
  const Model& model = problem.model();
  std::vector<Contact> contacts = start.contacts;
  if (contacts.empty()) {
    for (int element : start.elements) {
      if (element < 0 || element >= model.element_count()) {
        throw std::invalid_argument("polish: the start's element " + std::to_string(element) + " is out of range");
      }
      contacts.push_back({model.centre(element), model.inward_normal(element), element});
    }
  }
  if (contacts.empty()) throw std::invalid_argument("polish: the start has no contacts to polish (an empty result)");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const int element = contacts[i].element;
    if (element < 0 || element >= model.element_count()) {
      throw std::invalid_argument("polish: contact " + std::to_string(i) +
                                  " of the start names no element of the model (polish moves contacts from their "
                                  "host elements)");
    }
  }
  return contacts;
}

// A contact as a round of NLopt moves it: from its place, by its parameters times the scale
// along the tangents.
struct Anchor {
  SurfacePlace place;
  std::array<Eigen::Vector3d, 2> tangents;
  double scale = 1.0;
};

// One polishing: the rounds of NLopt, the best contacts seen and the trace.
class Polisher {
 public:
  Polisher(const Problem& problem, const PolishOptions& options, const Termination& termination,
           const std::vector<Contact>& start)
      : problem_(problem),
        options_(options),
        termination_(termination),
        walker_(problem.model(), candidate_flags(problem)) {
    for (const auto& contact : start) best_places_.push_back(walker_.place(contact.element, contact.point));
  }

  // Runs until a round improves nothing, the rounds run out or a limit is met, from a start
  // whose score is `start_score`. Returns the best places, empty when none beat the start.
  std::vector<SurfacePlace> run(const Score& start_score) {
    best_score_ = start_score;
    trace_.push_back({0.0, 0, start_score.resists, start_score.value});
    stop_ = target_met() ? std::optional<Status>(Status::target_reached) : out_of_budget();
    for (std::int64_t round = 0; round < options_.rounds && !stop_; ++round) {
      if (!improve_in_one_round()) break;
    }
    return improved_ ? best_places_ : std::vector<SurfacePlace>{};
  }

  const SurfaceWalker& walker() const { return walker_; }
  long long evaluations() const { return evaluations_; }
  double seconds() const { return clock_.seconds(); }
  const std::vector<TracePoint>& trace() const { return trace_; }
  // Why it stopped: a limit, or converged (stalled).
  Status status() const { return stop_.value_or(Status::stalled); }

 private:
  static std::vector<bool> candidate_flags(const Problem& problem) {
    if (problem.all_elements_are_candidates()) return {};
    std::vector<bool> flags(problem.model().element_count(), false);
    for (int id : problem.candidates()) flags[id] = true;
    return flags;
  }

  bool target_met() const {
    return termination_.target_quality && best_score_.resists &&
           best_score_.value >= *termination_.target_quality;
  }

  std::optional<Status> out_of_budget() const {
    const double seconds = clock_.seconds();
    if (const auto status = termination_.budget_exhausted(evaluations_, seconds)) return status;
    if (evaluations_ >= options_.evaluations) return Status::evaluation_limit;
    if (options_.seconds > 0.0 && seconds >= options_.seconds) return Status::time_limit;
    return std::nullopt;
  }

  // One NLopt run from the best places so far. True when it found better ones.
  bool improve_in_one_round() {
    anchors_.clear();
    for (const auto& place : best_places_) {
      anchors_.push_back({place, walker_.tangents(place.element), walker_.element_scale(place.element)});
    }
    anchor_value_ = best_score_.value;
    const unsigned parameters = static_cast<unsigned>(anchors_.size() * walker_.parameters_per_contact());
    nlopt::opt opt(nlopt_algorithm(options_.algorithm), parameters);
    opt.set_lower_bounds(-options_.reach);
    opt.set_upper_bounds(options_.reach);
    opt.set_initial_step(std::min(options_.step, options_.reach));
    opt.set_ftol_rel(options_.tolerance);
    opt.set_xtol_abs(options_.tolerance);
    opt.set_max_objective(&Polisher::objective_of, this);
    const Score before = best_score_;
    std::vector<double> x(parameters, 0.0);
    double value = 0.0;
    opt_ = &opt;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // NLopt could not go on for rounding: the best contacts seen so far stand.
    } catch (const nlopt::forced_stop&) {
      // Stopped by objective() for a limit or an error, recorded there.
    }
    opt_ = nullptr;
    if (error_) std::rethrow_exception(error_);
    return is_better(best_score_, before);
  }

  static double objective_of(unsigned n, const double* x, double* /*gradient: none*/, void* self) {
    return static_cast<Polisher*>(self)->objective(n, x);
  }

  // The score at parameters x, counted; the best is kept. A limit met or an error stops NLopt.
  double objective(unsigned n, const double* x) {
    try {
      // The anchors' own score is known: NLopt's first point costs no evaluation.
      if (std::all_of(x, x + n, [](double value) { return value == 0.0; })) return anchor_value_;
      if ((stop_ = out_of_budget())) {
        opt_->force_stop();
        return anchor_value_;
      }
      std::vector<SurfacePlace> places = places_at(x);
      std::vector<Contact> contacts;
      for (const auto& place : places) contacts.push_back(walker_.contact(place));
      const Score score = problem_.score(problem_.evaluate_contacts(contacts, nullptr, &evaluations_));
      if (is_better(score, best_score_)) {
        best_score_ = score;
        best_places_ = std::move(places);
        improved_ = true;
        trace_.push_back({clock_.seconds(), evaluations_, score.resists, score.value});
        if (target_met()) {
          stop_ = Status::target_reached;
          opt_->force_stop();
        }
      }
      return score.value;
    } catch (...) {
      error_ = std::current_exception();
      opt_->force_stop();
      return anchor_value_;
    }
  }

  std::vector<SurfacePlace> places_at(const double* x) const {
    const int per_contact = walker_.parameters_per_contact();
    std::vector<SurfacePlace> places;
    for (std::size_t c = 0; c < anchors_.size(); ++c) {
      const Anchor& anchor = anchors_[c];
      Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
      for (int k = 0; k < per_contact; ++k) displacement += x[c * per_contact + k] * anchor.scale * anchor.tangents[k];
      places.push_back(walker_.walk(anchor.place, displacement));
    }
    return places;
  }

  const Problem& problem_;
  const PolishOptions& options_;
  const Termination& termination_;
  SurfaceWalker walker_;
  const Stopwatch clock_;
  std::vector<Anchor> anchors_;
  double anchor_value_ = 0.0;
  std::vector<SurfacePlace> best_places_;
  Score best_score_;
  bool improved_ = false;
  long long evaluations_ = 0;
  std::vector<TracePoint> trace_;
  std::optional<Status> stop_;
  std::exception_ptr error_;
  nlopt::opt* opt_ = nullptr;
};

// Contacts in the order of their host elements, as every result lists them.
std::vector<Contact> by_element(std::vector<Contact> contacts) {
  std::stable_sort(contacts.begin(), contacts.end(),
                   [](const Contact& a, const Contact& b) { return a.element < b.element; });
  return contacts;
}

}  // namespace

const NameTable<PolishAlgorithm>& polish_algorithm_names() {
  static const NameTable<PolishAlgorithm> names = [] {
    std::vector<NameTable<PolishAlgorithm>::Name> listed;
    for (const auto& entry : kAlgorithms) listed.push_back({entry.value, entry.name});
    return NameTable<PolishAlgorithm>("polish algorithm", std::move(listed));
  }();
  return names;
}

const SettingsDeclaration<PolishOptions>& PolishOptions::declaration() {
  constexpr double kLargest = 1e6;
  static const auto declared =
      SettingsDeclaration<PolishOptions>()
          .text("init", &PolishOptions::init,
                "the start of --solver polish: swap (the swap solver's result, default settings) or element ids "
                "like 3,17,42, as many as --points")
          .choice("polish-algorithm", &PolishOptions::algorithm, polish_algorithm_names(),
                  "the NLopt algorithm: bobyqa (LN_BOBYQA), cobyla (LN_COBYLA), nelder-mead (LN_NELDERMEAD), "
                  "sbplx (LN_SBPLX), all local, or direct (GN_DIRECT_L, global over the box of +-reach)")
          .number("polish-step", &PolishOptions::step, 1e-6, kLargest,
                  "NLopt's initial step, in sizes of each contact's element (segment length, mean triangle edge); "
                  "at most --polish-reach")
          .number("polish-reach", &PolishOptions::reach, 1e-6, kLargest,
                  "how far one round may move each contact along each parameter, in element sizes; the next "
                  "round starts from the best contacts")
          .integer("polish-evaluations", &PolishOptions::evaluations, std::int64_t{1}, std::int64_t{1'000'000'000},
                   "evaluations for the whole polishing, every round included")
          .number("polish-seconds", &PolishOptions::seconds, 0.0, std::numeric_limits<double>::infinity(),
                  "seconds for the whole polishing; 0 = no limit of its own")
          .number("polish-tolerance", &PolishOptions::tolerance, 0.0, 1.0,
                  "a round ends when a step changes the quality by less than this fraction (NLopt's ftol_rel) or "
                  "every parameter by less than this many element sizes (xtol_abs)")
          .integer("polish-rounds", &PolishOptions::rounds, std::int64_t{1}, std::int64_t{1000},
                   "NLopt runs, each from the best contacts of the last; ends early when a round improves nothing");
  return declared;
}

void PolishOptions::validate() const {
  declaration().validate(*this);
  init_elements();
}

std::vector<int> PolishOptions::init_elements() const {
  if (init == kInitSwap) return {};
  std::vector<int> ids;
  std::string::size_type from = 0;
  for (;;) {
    const auto comma = init.find(',', from);
    const std::string field = init.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const bool digits = !field.empty() && field.size() <= 9 &&
                        std::all_of(field.begin(), field.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits) refuse_init(init, field.empty() ? "an empty id" : "'" + field + "' is not an element id");
    const int id = std::stoi(field);
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) refuse_init(init, "element " + field + " is repeated");
    ids.push_back(id);
    if (comma == std::string::npos) return ids;
    from = comma + 1;
  }
}

Result polish_result(const Problem& problem, const Result& start, const PolishOptions& options,
                     const Termination& termination) {
  options.validate();
  termination.validate();
  require_honoured_limits(termination, PolishSolver::kId, PolishSolver::honoured_limits());
  const std::vector<Contact> contacts = start_contacts(problem, start);
  const Quality start_quality = problem.report_contacts(contacts);

  Polisher polisher(problem, options, termination, contacts);
  const std::vector<SurfacePlace> best = polisher.run(problem.score(start_quality));

  Result result;
  result.solver = PolishSolver::kId;
  result.dimension = problem.model().dimension();
  result.seed = start.seed;
  result.start = start.solver;
  result.contacts = by_element(contacts);
  result.quality = start_quality;
  if (!best.empty()) {
    std::vector<Contact> moved;
    for (const auto& place : best) moved.push_back(polisher.walker().contact(place));
    const Quality quality = problem.report_contacts(moved);
    // The report recomputes what the search saw; keep the start unless it is strictly better.
    if (is_better(problem.score(quality), problem.score(start_quality))) {
      result.contacts = by_element(std::move(moved));
      result.quality = quality;
    }
  }
  for (const auto& contact : result.contacts) result.elements.push_back(contact.element);
  result.status = polisher.status();
  result.evaluations = polisher.evaluations();
  result.trace = polisher.trace();
  result.seconds = polisher.seconds();
  return result;
}

double polish_gain(const Problem& problem, const Result& start, const Result& polished) {
  return problem.score(polished.quality).value - problem.score(start.quality).value;
}

nlohmann::json polish_json(const Problem& problem, const Result& start, const Result& polished,
                           const PolishOptions& options) {
  nlohmann::json json = result_json(polished);
  json["solver"] = polished.solver;
  SettingValues settings;
  for (const auto& setting : PolishOptions::declaration().values(options)) {
    if (setting.name != "init") settings.push_back(setting);
  }
  json["settings"] = settings_json(settings);
  const double gain = polish_gain(problem, start, polished);
  const double base = std::abs(problem.score(start.quality).value);
  json["gain"] = gain;
  json["gain_relative"] = base > 0.0 ? nlohmann::json(gain / base) : nlohmann::json();
  return json;
}

PolishOptions take_polish_settings(ParamMap& settings) {
  ParamMap polish;
  for (const auto& setting : PolishOptions::declaration().settings()) {
    if (setting.name == "init") continue;  // the search's solver is the start
    const auto given = settings.find(setting.name);
    if (given == settings.end()) continue;
    polish.insert(*given);
    settings.erase(given);
  }
  PolishOptions options = PolishOptions::declaration().parse(polish, "--polish");
  options.validate();
  return options;
}

namespace {

// The start of --solver polish given as element ids: their centres, reported, not counted.
Result start_from_elements(const Problem& problem, std::vector<int> ids, std::uint64_t seed) {
  auto refuse = [&](const std::string& why) {
    throw std::invalid_argument("--init: " + why);
  };
  if (static_cast<int>(ids.size()) != problem.points()) {
    refuse(std::to_string(ids.size()) + " element ids given for " + std::to_string(problem.points()) + " points");
  }
  const auto& candidates = problem.candidates();
  for (int id : ids) {
    if (id >= problem.model().element_count()) {
      refuse("element " + std::to_string(id) + " is out of range (the model has " +
             std::to_string(problem.model().element_count()) + " elements)");
    }
    if (std::find(candidates.begin(), candidates.end(), id) == candidates.end()) {
      refuse("element " + std::to_string(id) + " is not a candidate");
    }
  }
  std::sort(ids.begin(), ids.end());
  Result start;
  start.solver = "init";
  start.start = "init";
  start.seed = seed;
  start.elements = ids;
  start.quality = problem.report(ids);
  const Score score = problem.score(start.quality);
  start.trace.push_back({0.0, 0, score.resists, score.value});
  return start;
}

}  // namespace

Result PolishSolver::search(const Problem& problem, const Termination& termination) {
  const Stopwatch clock;
  const std::vector<int> init = options_.init_elements();
  Result start = init.empty() ? make_solver("swap", {}, run_settings())->solve(problem, termination)
                              : start_from_elements(problem, init, run_settings().seed);

  // What the start left of the solve's budgets.
  Termination rest = termination;
  std::optional<Status> spent;
  if (rest.max_evaluations) {
    rest.max_evaluations = *rest.max_evaluations - start.evaluations;
    if (*rest.max_evaluations < 1) spent = Status::evaluation_limit;
  }
  if (rest.time_limit) {
    rest.time_limit = *rest.time_limit - clock.seconds();
    if (!(*rest.time_limit > 0.0)) spent = Status::time_limit;
  }
  const double polish_began = clock.seconds();
  const bool polishing = !spent && !start.elements.empty();
  Result result = polishing ? polish_result(problem, start, options_, rest) : start;
  if (spent) result.status = *spent;
  if (polishing) {
    // The start's trace, then the polishing's improvements (its first point is the start).
    std::vector<TracePoint> trace = start.trace;
    for (std::size_t i = 1; i < result.trace.size(); ++i) {
      TracePoint point = result.trace[i];
      point.seconds += polish_began;
      point.evaluations += start.evaluations;
      trace.push_back(point);
    }
    result.trace = std::move(trace);
    result.evaluations += start.evaluations;
  }
  result.solver = kId;
  result.seed = run_settings().seed;
  result.start = init.empty() ? kInitSwap : "init";
  result.start_element = -1;
  result.visits = start.visits;
  result.pruned = start.pruned;
  result.bound_evaluations = start.bound_evaluations;
  result.seconds = clock.seconds();
  start.runs.clear();
  result.runs = {start};
  return result;
}

}  // namespace holdfast
