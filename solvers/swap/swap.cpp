#include "swap/swap.h"

#include <holdfast/element_ids.h>
#include <holdfast/linf_quality.h>
#include <holdfast/parallel.h>
#include <holdfast/path_settings.h>
#include <holdfast/random.h>
#include <holdfast/support_bound.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace holdfast {
namespace {

// Nine digits at most: every id fits an int, and no model has a billion elements.
bool is_element_id(const std::string& text) {
  return !text.empty() && text.size() <= 9 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Hands out a sampling sequence one element at a time.
using Sequence = std::function<int()>;

struct Walk {
  std::string label;
  int start = -1;
  std::vector<int> initial;  // empty: the first m elements of the sequence
  Sequence sequence;
};

// What one walk may spend: its share of the solve's budgets, so that no walk's course depends on
// the others (or on how many run at once).
struct WalkLimits {
  std::optional<long long> evaluations;
  std::optional<double> seconds;  // of its own running time
};

struct WalkOutcome {
  Result run;
  // evaluations_after[v]: the walk's evaluations once it had visited v + 1 elements (v >= m - 1).
  std::vector<long long> evaluations_after;
  // For each point of run.trace, the number of elements visited when it was recorded.
  std::vector<long long> trace_visits;
  // The kernel's refusal of the set the walk ended on (UnevaluableSet): the walk then reports no set.
  std::optional<std::string> refusal;
};

// Progress of every walk of one solve, for the progress line.
struct SharedProgress {
  std::atomic<long long> visits{0};
  std::atomic<int> walks_done{0};
  std::mutex mutex;
  std::optional<Score> best;
};

WalkOutcome walk(const Problem& problem, const Termination& termination, const WalkLimits& limits, const Walk& plan,
                 std::uint64_t seed, bool prune, const Stopwatch& solve_clock, SharedProgress& shared,
                 const std::function<void()>& report) {
  const Stopwatch clock;
  const double started = solve_clock.seconds();
  Termination own = termination;  // the walk's limits: its shares of the budgets
  own.max_evaluations = limits.evaluations;
  own.time_limit = limits.seconds;

  WalkOutcome outcome;
  Result& run = outcome.run;
  run.solver = "swap";
  run.seed = seed;
  run.start = plan.label;
  run.start_element = plan.start;

  long long evaluations = 0;
  auto trace_point = [&](const Score& score, long long visits) {
    run.trace.push_back({started + clock.seconds(), evaluations, score.resists, score.value});
    outcome.trace_visits.push_back(visits);
  };
  auto offer = [&](const Score& score) {
    std::lock_guard<std::mutex> lock(shared.mutex);
    if (!shared.best || is_better(score, *shared.best)) shared.best = score;
  };

  std::vector<int> set = plan.initial;
  while (static_cast<int>(set.size()) < problem.points()) set.push_back(plan.sequence());
  run.visited_elements = set;
  long long visits = problem.points();
  shared.visits += visits;
  Directions directions;
  Score score = problem.score(problem.evaluate(set, prune ? &directions : nullptr, &evaluations));
  outcome.evaluations_after.assign(static_cast<std::size_t>(visits), evaluations);
  trace_point(score, visits);
  offer(score);

  // The current set's critical directions and its members' support values along them.
  SupportBounds bounds(problem.wrenches());
  Eigen::MatrixXd member_supports;
  Eigen::VectorXd incoming_supports;
  auto adopt_directions = [&] {
    bounds.set_directions(directions);
    bounds.contact_supports(set, member_supports);
  };
  if (prune) adopt_directions();

  long long stall = 0;
  for (;;) {
    SearchState state;
    state.best_force_closure = score.resists;
    state.best_measure = score.value;
    state.visits = visits;
    state.stall = stall;
    state.evaluations = evaluations;
    state.seconds = clock.seconds();
    if (const auto stop = own.should_stop(state)) {
      run.status = *stop;
      break;
    }
    const int incoming = plan.sequence();
    if (incoming < 0) {
      run.status = Status::exhausted;
      break;
    }
    ++visits;
    ++shared.visits;
    run.visited_elements.push_back(incoming);
    const int replaced = SwapSolver::member_to_replace(problem, set, incoming);
    bool ruled_out = false;
    if (prune && bounds.direction_count() > 0) {
      bounds.contact_supports(incoming, incoming_supports);
      ruled_out = !problem.may_beat(support_bound(member_supports, replaced, &incoming_supports, problem.force_norm()), score);
    }
    if (ruled_out) {
      ++run.pruned;
      ++stall;
    } else {
      std::vector<int> trial = set;
      trial[replaced] = incoming;
      Directions trial_directions;
      const Score trial_score =
          problem.score(problem.evaluate(trial, prune ? &trial_directions : nullptr, &evaluations));
      if (is_better(trial_score, score)) {
        set = std::move(trial);
        score = trial_score;
        stall = 0;
        trace_point(score, visits);
        offer(score);
        if (prune) {
          directions = std::move(trial_directions);
          adopt_directions();
        }
      } else {
        ++stall;
      }
    }
    outcome.evaluations_after.push_back(evaluations);
    if (visits % 16 == 0) report();
  }

  std::sort(set.begin(), set.end());
  std::sort(run.visited_elements.begin(), run.visited_elements.end());
  run.elements = set;
  try {
    run.quality = problem.report(set);
  } catch (const UnevaluableSet& refusal) {
    // A set beyond the linf kernel has no Q1 to report: the walk reports no set (its measures
    // null), names it, and the search takes the best of the other walks.
    outcome.refusal = refusal.what();
    std::string ids;
    for (int id : set) ids += (ids.empty() ? "" : " ") + std::to_string(id);
    run.message = "ended on the set " + ids + ", beyond the linf kernel (nearly flat): its Q1 is not known";
    run.elements.clear();
  }
  run.visits = visits;
  run.evaluations = evaluations;
  run.bound_evaluations = bounds.bound_evaluations();
  run.seconds = clock.seconds();
  return outcome;
}

// The starts' traces merged as if the walks ran in lockstep, one visit each in turn: a point
// recorded at visit v counts every walk's evaluations up to its own visit v. Independent of the
// threads and of the order the walks finished in.
std::vector<TracePoint> lockstep_trace(const std::vector<WalkOutcome>& walks) {
  struct Event {
    long long visit;
    std::size_t walk, point;
  };
  std::vector<Event> events;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    for (std::size_t p = 0; p < walks[w].trace_visits.size(); ++p) events.push_back({walks[w].trace_visits[p], w, p});
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.visit != b.visit ? a.visit < b.visit : a.walk < b.walk;
  });
  std::vector<TracePoint> trace;
  std::optional<Score> best;
  for (const Event& event : events) {
    const TracePoint& point = walks[event.walk].run.trace[event.point];
    const Score score{point.force_closure, point.value};
    if (best && !is_better(score, *best)) continue;
    best = score;
    long long evaluations = 0;
    for (const auto& other : walks) {
      if (other.evaluations_after.empty()) continue;
      const std::size_t at = std::min<std::size_t>(static_cast<std::size_t>(event.visit - 1), other.evaluations_after.size() - 1);
      evaluations += other.evaluations_after[at];
    }
    trace.push_back({point.seconds, evaluations, point.force_closure, point.value});
  }
  return trace;
}

// Each walk's share of the budgets: an equal part of the evaluations (the remainder to the first
// walks, at least one each); of the time, what the walks can each have when `threads` of them
// run at once.
std::vector<WalkLimits> share_budgets(const Termination& termination, std::size_t walks, std::size_t threads) {
  std::vector<WalkLimits> limits(walks);
  const auto count = static_cast<long long>(walks);
  for (std::size_t r = 0; r < walks; ++r) {
    if (termination.max_evaluations) {
      const long long extra = static_cast<long long>(r) < *termination.max_evaluations % count ? 1 : 0;
      limits[r].evaluations = std::max(1LL, *termination.max_evaluations / count + extra);
    }
    if (termination.time_limit) {
      limits[r].seconds = *termination.time_limit * static_cast<double>(threads) / static_cast<double>(walks);
    }
  }
  return limits;
}

// The solve's result from its walks: the best walk's set, every walk's counts and run, and the
// status. `never_started[r]` says why walk r did not run, if it did not.
Result combine_walks(const Problem& problem, const std::vector<WalkOutcome>& outcomes,
                     const std::vector<std::optional<Status>>& never_started) {
  Result result;
  std::optional<std::size_t> best;
  for (std::size_t r = 0; r < outcomes.size(); ++r) {
    const Result& run = outcomes[r].run;
    if (run.elements.empty()) continue;  // skipped
    if (!best || is_better(problem.score(run.quality), problem.score(outcomes[*best].run.quality))) best = r;
  }
  for (const auto& outcome : outcomes) {
    result.visits += outcome.run.visits;
    result.evaluations += outcome.run.evaluations;
    result.pruned += outcome.run.pruned;
    result.bound_evaluations += outcome.run.bound_evaluations;
    result.visited_elements.insert(result.visited_elements.end(), outcome.run.visited_elements.begin(),
                                   outcome.run.visited_elements.end());
    result.runs.push_back(outcome.run);
  }
  std::sort(result.visited_elements.begin(), result.visited_elements.end());
  result.visited_elements.erase(std::unique(result.visited_elements.begin(), result.visited_elements.end()),
                                result.visited_elements.end());
  if (!best) {
    // Every walk that ran ended on a set the kernel cannot evaluate: nothing to report but that.
    for (const auto& outcome : outcomes) {
      if (outcome.refusal) throw UnevaluableSet(*outcome.refusal);
    }
    // The budget was gone before the first start.
    result.status = never_started.front().value_or(Status::skipped);
    return result;
  }
  const Result& chosen = outcomes[*best].run;
  result.elements = chosen.elements;
  result.quality = chosen.quality;
  result.start = chosen.start;
  result.start_element = chosen.start_element;
  // A limit of the whole solve that cut any walk short says why the search stopped.
  result.status = chosen.status;
  for (std::size_t r = 0; r < outcomes.size(); ++r) {
    const Status status = never_started[r].value_or(outcomes[r].run.status);
    if (status == Status::cancelled || status == Status::time_limit || status == Status::evaluation_limit) {
      result.status = status;
      break;
    }
  }
  result.trace = lockstep_trace(outcomes);
  return result;
}

// The sequence without the members of `initial` (ascending), which the walk holds from its start.
Sequence skipping(Sequence sequence, std::vector<int> initial) {
  if (initial.empty()) return sequence;
  return [sequence = std::move(sequence), initial = std::move(initial)] {
    int next = sequence();
    while (next >= 0 && std::binary_search(initial.begin(), initial.end(), next)) next = sequence();
    return next;
  };
}

// The start element and the sampling sequence of start `label`, the `index`-th of the solve, the
// walk beginning with `initial` when it is not empty.
Walk plan_walk(const SwapOptions& options_, std::uint64_t seed, const Problem& problem, const ElementGraph* graph,
               const std::string& label, std::size_t index, const std::vector<int>& initial) {
  const auto& candidates = problem.candidates();
  const Model& model = problem.model();
  auto rng = std::make_shared<Rng>(derive_seed(seed, index));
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
  plan.initial = initial;
  plan.sequence = skipping(std::move(plan.sequence), initial);
  return plan;
}

}  // namespace

const SettingsDeclaration<SwapOptions>& SwapOptions::declaration() {
  // Farthest-point (deterministic) sampling alone measures distances.
  const auto deterministic_only = [](SettingsDeclaration<SwapOptions>& setting) {
    setting.only_with("sampling", {"deterministic"}, "which measures no distances");
  };
  static const auto declared =
      declare_path_settings(SettingsDeclaration<SwapOptions>().choice(
                                "sampling", &SwapOptions::sampling, sampling_names(),
                                "the order in which a walk tries elements: deterministic (farthest point first), "
                                "random (seeded) or manual (the --candidates order)"),
                            &SwapOptions::distance, &SwapOptions::neighborhood, "farthest-point distance",
                            deterministic_only)
          .list("starts", &SwapOptions::starts,
                ListItems{{"closest", "furthest", "random"}, "element ids", is_element_id},
                "one walk from each start (closest to or furthest from the centroid, seeded random, or an "
                "element); the best result is kept")
          .only_with("sampling", {"deterministic", "random"}, "which visits the --candidates list in order")
          .flag("prune", &SwapOptions::prune,
                "evaluate every trial set instead of ruling out, unevaluated, those whose support-value bound "
                "shows they cannot beat the current set; the walk and its result are the same either way")
          .text("init", &SwapOptions::init,
                "the set each walk begins with: sequence (the first m elements of its sampling sequence) or m "
                "element ids (3,17,42), which its sequence then skips");
  return declared;
}

void SwapOptions::validate() const {
  declaration().validate(*this);
  if (init == "sequence" || element_id_list(init)) return;
  if (init == "swap") {
    throw std::invalid_argument("--init swap is for --solver anneal only: swap's walks begin with the first m "
                                "elements of their sequences (--init sequence) or with m element ids (--init 3,17,42)");
  }
  throw std::invalid_argument("--init: '" + init + "' is not valid (expected sequence or a comma list of element ids)");
}

// Each walk stops through should_stop, so every limit of a walk; of the whole solve's, the two
// budgets it shares among its walks (share_budgets).
std::vector<Limit> SwapSolver::honoured_limits() {
  return walk_limits_and({Limit::max_evaluations, Limit::time_limit});
}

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

Result SwapSolver::search(const Problem& problem, const Termination& termination) {
  if (options_.sampling == Sampling::manual && problem.all_elements_are_candidates()) {
    throw std::invalid_argument("--sampling manual visits the --candidates list in its order: give --candidates");
  }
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

  const std::vector<std::string> labels =
      options_.sampling == Sampling::manual ? std::vector<std::string>{"manual"} : options_.starts;
  std::vector<int> initial;
  if (const auto ids = element_id_list(options_.init)) initial = initial_set(problem, *ids);
  std::vector<Walk> plans;
  for (std::size_t r = 0; r < labels.size(); ++r) {
    plans.push_back(plan_walk(options_, run_settings().seed, problem, graph.get(), labels[r], r, initial));
  }

  const std::size_t walks = plans.size();
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(run_settings().thread_count()), walks);
  const std::vector<WalkLimits> limits = share_budgets(termination, walks, threads);

  const Stopwatch clock;
  SharedProgress shared;
  const long long total_visits = static_cast<long long>(walks) * static_cast<long long>(
      termination.max_visits ? std::min<long long>(*termination.max_visits, static_cast<long long>(candidates.size()))
                             : static_cast<long long>(candidates.size()));
  auto report = [&] {
    const long long visits = shared.visits.load();
    Progress progress;
    progress.done = static_cast<double>(visits);
    progress.total = static_cast<double>(total_visits);
    progress.unit = "visits";
    progress.evaluations = problem.evaluations();
    progress.seconds = clock.seconds();
    progress.detail = std::to_string(shared.walks_done.load()) + " of " + std::to_string(walks) + " starts done";
    {
      std::lock_guard<std::mutex> lock(shared.mutex);
      if (shared.best) {
        progress.best = shared.best->value;
        progress.best_force_closure = shared.best->resists;
      }
    }
    report_progress(progress);
  };

  std::vector<WalkOutcome> outcomes(walks);
  std::vector<std::optional<Status>> never_started(walks);  // why a walk did not run
  parallel_for(walks, static_cast<int>(threads), [&](std::size_t r) {
    // Each walk has its own share of the time, so only a cancelled solve starts no more walks.
    if (termination.cancel && termination.cancel->load(std::memory_order_relaxed)) {
      outcomes[r].run.solver = name();
      outcomes[r].run.seed = run_settings().seed;
      outcomes[r].run.start = plans[r].label;
      outcomes[r].run.start_element = plans[r].start;
      outcomes[r].run.status = Status::skipped;
      never_started[r] = Status::cancelled;
      return;
    }
    outcomes[r] = walk(problem, termination, limits[r], plans[r], run_settings().seed, options_.prune, clock, shared, report);
    ++shared.walks_done;
    report();
  });

  Result result = combine_walks(problem, outcomes, never_started);
  result.solver = name();
  result.seed = run_settings().seed;
  result.seconds = clock.seconds();
  return result;
}

}  // namespace holdfast
