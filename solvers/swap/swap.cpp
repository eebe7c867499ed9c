#include "swap/swap.h"

#include <holdfast/random.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace holdfast {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (char c : text) {
    if (c == ',') {
      items.push_back(item);
      item.clear();
    } else if (c != ' ') {
      item.push_back(c);
    }
  }
  items.push_back(item);
  return items;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

bool is_element_id(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Hands out a sampling sequence one element at a time.
using Sequence = std::function<int()>;

struct Walk {
  std::string label;
  int start = -1;
  Sequence sequence;
};

// State shared by the walks of one solve: the clock, the evaluation baseline and the overall trace.
struct SolveContext {
  const Problem& problem;
  const Termination& termination;
  Stopwatch clock;
  long long evaluations_at_start;
  std::vector<TracePoint> trace;
  std::optional<Score> best;

  long long evaluations() const { return problem.evaluations() - evaluations_at_start; }

  TracePoint point(const Score& score) const { return {clock.seconds(), evaluations(), score.force_closure, score.value}; }

  void offer(const Score& score) {
    if (!best || is_better(score, *best)) {
      best = score;
      trace.push_back(point(score));
    }
  }
};

Result walk(SolveContext& context, const Walk& plan, std::uint64_t seed) {
  const Problem& problem = context.problem;
  const double started = context.clock.seconds();
  const long long evaluations_before = context.evaluations();

  Result run;
  run.solver = "swap";
  run.seed = seed;
  run.start = plan.label;
  run.start_element = plan.start;

  std::vector<int> set;
  while (static_cast<int>(set.size()) < problem.points()) set.push_back(plan.sequence());
  long long visits = problem.points();
  Score score = problem.score(problem.evaluate(set));
  run.trace.push_back(context.point(score));
  context.offer(score);

  long long stall = 0;
  for (;;) {
    SearchState state;
    state.best_force_closure = score.force_closure;
    state.best_measure = score.value;
    state.visits = visits;
    state.stall = stall;
    state.evaluations = context.evaluations();
    state.seconds = context.clock.seconds();
    if (const auto stop = context.termination.should_stop(state)) {
      run.status = *stop;
      break;
    }
    const int incoming = plan.sequence();
    if (incoming < 0) {
      run.status = Status::exhausted;
      break;
    }
    ++visits;
    std::vector<int> trial = set;
    trial[SwapSolver::member_to_replace(problem, set, incoming)] = incoming;
    const Score trial_score = problem.score(problem.evaluate(trial));
    if (is_better(trial_score, score)) {
      set = std::move(trial);
      score = trial_score;
      stall = 0;
      run.trace.push_back(context.point(score));
      context.offer(score);
    } else {
      ++stall;
    }
  }

  std::sort(set.begin(), set.end());
  run.elements = set;
  run.quality = problem.report(set);
  run.visits = visits;
  run.evaluations = context.evaluations() - evaluations_before;
  run.seconds = context.clock.seconds() - started;
  return run;
}

}  // namespace

void SwapOptions::validate() const {
  if (sampling == Sampling::manual) return;  // the candidate list is the whole sequence
  if (starts.empty()) throw std::invalid_argument("at least one start is needed");
  for (const auto& start : starts) {
    if (start != "closest" && start != "furthest" && start != "random" && !is_element_id(start)) {
      throw std::invalid_argument("unknown start '" + start + "' (expected closest, furthest, random or an element id)");
    }
    // Element ids are ints; a longer number is no element of any model (and std::stoi would throw).
    if (is_element_id(start) && (start.size() > 10 || std::stoll(start) > std::numeric_limits<int>::max())) {
      throw std::invalid_argument("the start element " + start + " is out of range (element ids go up to " +
                                  std::to_string(std::numeric_limits<int>::max()) + " at most)");
    }
  }
}

ParamList SwapOptions::to_params() const {
  return {{"sampling", to_string(sampling)},
          {"distance", to_string(distance)},
          {"neighborhood", to_string(neighborhood)},
          {"starts", sampling == Sampling::manual ? "manual" : join(starts)},
          {"seed", std::to_string(seed)}};
}

std::vector<std::string> SwapOptions::setting_names() { return {"sampling", "distance", "neighborhood", "starts", "seed"}; }

SwapOptions SwapOptions::from_params(const ParamMap& given) {
  ParamMap params = given;
  SwapOptions options;
  options.sampling = sampling_from_string(take_param(params, "sampling", to_string(options.sampling)));
  options.distance = distance_kind_from_string(take_param(params, "distance", to_string(options.distance)));
  options.neighborhood = neighborhood_from_string(take_param(params, "neighborhood", to_string(options.neighborhood)));
  if (params.count("starts")) options.starts = split_list(take_param(params, "starts", ""));
  options.seed = parse_seed_param(take_param(params, "seed", std::to_string(options.seed)));
  reject_unknown_params(params, "swap");
  options.validate();
  return options;
}

SwapSolver::SwapSolver(SwapOptions options) : options_(std::move(options)) { options_.validate(); }

int SwapSolver::member_to_replace(const Problem& problem, const std::vector<int>& set, int incoming) {
  const Eigen::MatrixXd& directions = problem.wrenches().normal_wrench_directions();
  std::vector<double> cosines(set.size());
  double largest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < set.size(); ++i) {
    cosines[i] = directions.col(set[i]).dot(directions.col(incoming));
    largest = std::max(largest, cosines[i]);
  }
  // Cosines lie in [-1, 1]: the tie margin is absolute.
  int chosen = -1;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (cosines[i] >= largest - kTieTolerance && (chosen < 0 || set[i] < set[chosen])) chosen = static_cast<int>(i);
  }
  return chosen;
}

Result SwapSolver::solve(const Problem& problem, const Termination& termination) {
  termination.validate();
  const auto& candidates = problem.candidates();
  const Model& model = problem.model();
  if (termination.max_visits && *termination.max_visits < problem.points()) {
    throw std::invalid_argument("the visit limit (" + std::to_string(*termination.max_visits) +
                                ") must be at least the number of points (" + std::to_string(problem.points()) +
                                "): the initial set alone visits that many");
  }

  // The graph is needed only for deterministic sampling; it is shared by every start.
  std::unique_ptr<ElementGraph> graph;
  if (options_.sampling == Sampling::deterministic) {
    graph = std::make_unique<ElementGraph>(model, options_.neighborhood, options_.distance);
  }

  SolveContext context{problem, termination, Stopwatch(), problem.evaluations(), {}, std::nullopt};
  std::vector<Result> runs;
  std::optional<Status> budget_stop;
  const std::vector<std::string> labels =
      options_.sampling == Sampling::manual ? std::vector<std::string>{"manual"} : options_.starts;
  for (std::size_t r = 0; r < labels.size(); ++r) {
    if ((budget_stop = termination.budget_exhausted(context.evaluations(), context.clock.seconds()))) break;
    const std::string& label = labels[r];
    auto rng = std::make_shared<Rng>(derive_seed(options_.seed, r));
    Walk plan;
    plan.label = label;
    if (label == "manual") {
      plan.start = candidates.front();
    } else if (label == "closest") {
      plan.start = closest_element(model, candidates, model.centroid());
    } else if (label == "furthest") {
      plan.start = furthest_element(model, candidates, model.centroid());
    } else if (label == "random") {
      plan.start = candidates[rng->below(candidates.size())];
    } else {
      plan.start = std::stoi(label);
      if (std::find(candidates.begin(), candidates.end(), plan.start) == candidates.end()) {
        throw std::invalid_argument("the start element " + label + " is not a candidate");
      }
    }

    switch (options_.sampling) {
      case Sampling::deterministic: {
        auto sequence = std::make_shared<FarthestPointSequence>(*graph, candidates, plan.start);
        plan.sequence = [sequence] { return sequence->next(); };
        break;
      }
      case Sampling::random:
      case Sampling::manual: {
        auto order = std::make_shared<std::vector<int>>(
            options_.sampling == Sampling::random ? random_order(candidates, plan.start, *rng) : candidates);
        auto position = std::make_shared<std::size_t>(0);
        plan.sequence = [order, position] { return *position < order->size() ? (*order)[(*position)++] : -1; };
        break;
      }
    }
    runs.push_back(walk(context, plan, options_.seed));
    report_progress(static_cast<double>(r + 1) / labels.size(), "swap: start " + label + " done");
    if (runs.back().status == Status::target_reached) break;  // nothing more to look for
    if (runs.back().status == Status::time_limit || runs.back().status == Status::evaluation_limit ||
        runs.back().status == Status::cancelled) {
      budget_stop = runs.back().status;
      break;
    }
  }

  Result result;
  result.solver = name();
  result.seed = options_.seed;
  if (runs.empty()) {  // the budget was gone before the first start
    result.status = budget_stop.value_or(Status::exhausted);
    return result;
  }
  std::size_t best = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    if (is_better(problem.score(runs[r].quality), problem.score(runs[best].quality))) best = r;
  }
  result.elements = runs[best].elements;
  result.quality = runs[best].quality;
  result.start = runs[best].start;
  result.start_element = runs[best].start_element;
  result.status = budget_stop.value_or(runs[best].status);
  for (const auto& run : runs) result.visits += run.visits;
  result.evaluations = context.evaluations();
  result.seconds = context.clock.seconds();
  result.trace = context.trace;
  result.runs = std::move(runs);
  return result;
}

}  // namespace holdfast
