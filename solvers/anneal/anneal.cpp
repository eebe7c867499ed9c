#include "anneal/anneal.h"

#include "anneal/replacement_draw.h"
#include "registry.h"

#include <holdfast/element_ids.h>
#include <holdfast/path_settings.h>
#include <holdfast/random.h>
#include <holdfast/sampling.h>
#include <holdfast/support_bound.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace holdfast {
namespace {

// The initial temperature's sampled moves take at most this fraction (its inverse) of the budget.
constexpr long long kSampleShare = 10;

// The energy the Metropolis rule compares: the score's value. Force-closure sets have positive
// values (Q1 or Q2) and the others values <= 0 (signed Q1, or 0 under the paper's ranking), so
// that a larger energy is exactly a better score (is_better, up to its tie tolerance).
double energy(const Score& score) { return score.value; }

struct SetHash {
  std::size_t operator()(const std::vector<int>& set) const {
    std::uint64_t hash = set.size();
    for (int e : set) hash = derive_seed(hash, static_cast<std::uint64_t>(e));
    return static_cast<std::size_t>(hash);
  }
};

// The scores of the sets evaluated so far: a chain comes back to the same sets often, and a set
// met again costs no evaluation. Bounded, so that a long run on a large model stays small.
class ScoreMemory {
 public:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;

  const Score* find(const std::vector<int>& sorted) const {
    const auto it = scores_.find(sorted);
    return it == scores_.end() ? nullptr : &it->second;
  }
  void remember(const std::vector<int>& sorted, const Score& score) {
    if (scores_.size() < kCapacity) scores_.emplace(sorted, score);
  }

 private:
  std::unordered_map<std::vector<int>, Score, SetHash> scores_;
};

struct Evaluated {
  std::vector<int> set;  // ascending
  Score score;
  Directions directions;
};

// Told now and then how far the run has gone (0 to 1) and where it is.
using ProgressReport = std::function<void(const Progress&)>;

// One annealing chain: the current set, the best set seen, the counts and the trace.
class Annealer {
 public:
  Annealer(const Problem& problem, const AnnealOptions& options, const Termination& termination, long long budget,
           std::uint64_t seed, const Stopwatch& clock, ProgressReport report)
      : problem_(problem),
        options_(options),
        termination_(termination),
        budget_(budget),
        clock_(clock),
        rng_(derive_seed(seed, 0)),
        draw_(problem.model(), options.neighborhood, options.distance, problem.candidates()),
        bounds_(problem.wrenches()),
        bounding_(options.prune && problem.measure() == Measure::q1),
        in_set_(problem.model().element_count(), 0),
        report_(std::move(report)) {}

  // What came before the chain (a swap run for --init swap): its evaluations and trace.
  void carry(long long evaluations, const std::vector<TracePoint>& trace) {
    evaluations_ = evaluations;
    trace_ = trace;
    if (!trace_.empty()) best_score_ = Score{trace_.back().force_closure, trace_.back().value};
  }

  // Evaluates `initial` and anneals from it until the schedule or a limit ends the run. Moves
  // reach at most twice the eccentricity of `reach_from`, at least the graph's diameter.
  Status run(const std::vector<int>& initial, int reach_from) {
    reach_ = 2.0 * draw_.eccentricity(reach_from);
    Evaluated first = evaluate(sorted(initial));
    adopt(initial, first.score, &first.directions);
    if (const auto stop = limit_met()) return *stop;
    if (initial.size() == problem_.candidates().size()) return Status::exhausted;  // the only set
    initial_temperature_ = options_.initial_temperature > 0.0 ? options_.initial_temperature : estimate_temperature();
    if (const auto stop = limit_met()) return *stop;
    return anneal();
  }

  Result result(const std::string& solver) const {
    Result result;
    result.solver = solver;
    result.elements = best_.set;
    result.quality = problem_.report(best_.set);
    result.evaluations = evaluations_;
    result.pruned = pruned_;
    result.bound_evaluations = bounds_.bound_evaluations();
    result.visits = moves_;
    result.trace = trace_;
    return result;
  }

 private:
  static std::vector<int> sorted(std::vector<int> set) {
    std::sort(set.begin(), set.end());
    return set;
  }

  Evaluated evaluate(std::vector<int> set) {
    Evaluated evaluated;
    evaluated.score = problem_.score(problem_.evaluate(set, bounding_ ? &evaluated.directions : nullptr, &evaluations_));
    evaluated.set = std::move(set);
    memory_.remember(evaluated.set, evaluated.score);
    if (!best_score_ || is_better(evaluated.score, *best_score_)) {
      best_score_ = evaluated.score;
      best_ = evaluated;
      trace_.push_back({clock_.seconds(), evaluations_, evaluated.score.resists, evaluated.score.value});
    } else if (best_.set.empty()) {
      best_ = evaluated;  // a warm start's result, evaluated again: its score is already in the trace
    }
    return evaluated;
  }

  // Makes `members` the current set; new critical directions, when given, tighten the bounds.
  void adopt(const std::vector<int>& members, const Score& score, const Directions* directions) {
    for (int e : members_) in_set_[e] = 0;
    members_ = members;
    for (int e : members_) in_set_[e] = 1;
    score_ = score;
    if (!bounding_) return;
    if (directions) bounds_.set_directions(*directions);
    bounds_.contact_supports(members_, member_supports_);
  }

  std::optional<Status> limit_met() const {
    SearchState state;
    if (best_score_) {
      state.best_force_closure = best_score_->resists;
      state.best_measure = best_score_->value;
    }
    state.evaluations = evaluations_;
    state.seconds = clock_.seconds();
    return termination_.should_stop(state);
  }

  // A replacement for the member at `position`, reaching at most `tau` (0..1] of the way.
  int draw_replacement(int position, double tau) {
    const int m = static_cast<int>(members_.size());
    if (rng_.uniform() < options_.global_moves) return draw_.anywhere(in_set_, m, rng_);
    const double radius = reach_ * ingber_step(tau, rng_.uniform());
    const int near = draw_.near(members_[position], radius, options_.near_choices, in_set_, rng_);
    return near >= 0 ? near : draw_.anywhere(in_set_, m, rng_);  // no candidate reachable on the graph
  }

  // An upper bound on the energy of the current set with the member at `position` replaced by
  // `incoming`; infinite when there are no bounds (measure Q2, --no-prune, a flat set).
  double trial_bound(int position, int incoming) {
    if (!bounding_ || bounds_.direction_count() == 0) return std::numeric_limits<double>::infinity();
    bounds_.contact_supports(incoming, incoming_supports_);
    return problem_.value_bound(support_bound(member_supports_, position, &incoming_supports_, problem_.force_norm()));
  }

  struct Proposal {
    int position = 0, incoming = 0;
    double bound = 0.0;
  };

  // The most promising of move-candidates drawn moves: the largest bound on its energy.
  Proposal propose(double tau) {
    Proposal chosen;
    for (int k = 0; k < options_.move_candidates; ++k) {
      Proposal drawn;
      drawn.position = static_cast<int>(rng_.below(members_.size()));
      drawn.incoming = draw_replacement(drawn.position, tau);
      drawn.bound = trial_bound(drawn.position, drawn.incoming);
      if (k == 0 || drawn.bound > chosen.bound) chosen = drawn;
    }
    return chosen;
  }

  // One Metropolis move at temperature `temperature` (tau of the initial one). The threshold is
  // drawn first, so a trial whose bound lies below it need not be evaluated: it would be refused.
  void move(double temperature, double tau) {
    ++moves_;
    const Proposal proposal = propose(tau);
    const double threshold = energy(score_) + temperature * std::log(1.0 - rng_.uniform());
    std::vector<int> trial = members_;
    trial[proposal.position] = proposal.incoming;
    const std::vector<int> key = sorted(trial);
    ++idle_;
    if (const Score* known = memory_.find(key)) {
      if (energy(*known) >= threshold) adopt(trial, *known, nullptr);
      return;
    }
    if (proposal.bound < threshold) {
      ++pruned_;
      return;
    }
    idle_ = 0;
    const Evaluated evaluated = evaluate(key);
    if (energy(evaluated.score) >= threshold) adopt(trial, evaluated.score, &evaluated.directions);
  }

  // The initial temperature: a worsening move of the average size among sampled moves from the
  // current set is accepted with probability initial_acceptance.
  double estimate_temperature() {
    double worsening = 0.0, changed = 0.0;
    int worse = 0, different = 0;
    // At most a tenth of what is left of the budget: a small budget is for the chain, not the samples.
    const long long samples = std::min<long long>(options_.temperature_samples,
                                                  std::max(1LL, (budget_ - evaluations_) / kSampleShare));
    for (long long s = 0; s < samples && evaluations_ < budget_ && !limit_met(); ++s) {
      ++moves_;
      const int position = static_cast<int>(rng_.below(members_.size()));
      std::vector<int> trial = members_;
      trial[position] = draw_replacement(position, 1.0);
      const std::vector<int> key = sorted(trial);
      const Score* known = memory_.find(key);
      const double delta = energy(known ? *known : evaluate(key).score) - energy(score_);
      if (delta < 0.0) {
        worsening -= delta;
        ++worse;
      }
      if (delta != 0.0) {
        changed += std::abs(delta);
        ++different;
      }
    }
    const double size = worse > 0 ? worsening / worse : different > 0 ? changed / different : 0.0;
    // All sampled moves alike (a flat start under the paper's ranking): any small temperature.
    if (size <= 0.0) return 1e-3 * problem_.wrenches().scale();
    return size / -std::log(options_.initial_acceptance);
  }

  // How far the run has gone, 0 to 1: the largest of the shares spent of the evaluations, the
  // moves and the time left when the annealing began.
  double progress() const {
    const double evaluations = static_cast<double>(std::max(1LL, budget_ - start_evaluations_));
    double spent = std::max(static_cast<double>(evaluations_ - start_evaluations_) / evaluations,
                            static_cast<double>(moves_ - start_moves_) / (AnnealSolver::kMovesPerEvaluation * evaluations));
    if (termination_.time_limit) {
      const double seconds = *termination_.time_limit - start_seconds_;
      spent = std::max(spent, seconds > 0.0 ? (clock_.seconds() - start_seconds_) / seconds : 1.0);
    }
    return spent;
  }

  // Cycles of cooling from the initial temperature to final-ratio times it: reheats + 1 equal
  // parts of the budget, and a part cut short, from the best set, whenever the chain is frozen
  // (frozen-moves moves in a row that evaluated nothing: every set it reaches is known or refused).
  Status anneal() {
    start_evaluations_ = evaluations_;
    start_moves_ = moves_;
    start_seconds_ = clock_.seconds();
    const double part = 1.0 / (options_.reheats + 1);
    double from = 0.0, to = part;  // the cycle, in shares of the budget
    int cycle = 0;
    // The last report says where the schedule ended: 100 % and the final temperature when a
    // budget ran out, less when the run was stopped early (a target, a cancel).
    const auto finish = [&](Status status) {
      const double done = std::min(1.0, progress());
      report(done, cycle, initial_temperature_ * temperature_fraction(options_.cooling, (done - from) / (to - from),
                                                                      options_.final_ratio, options_.ingber_dimensions));
      return status;
    };
    for (;;) {
      if (const auto stop = limit_met()) return finish(*stop);
      const double done = progress();
      // The clock read again here may have passed the time limit since limit_met() read it: then
      // the limit ended the run, not the budget of the schedule.
      if (done >= 1.0) return finish(limit_met().value_or(Status::exhausted));
      const bool frozen = options_.frozen_moves > 0 && idle_ >= options_.frozen_moves;
      if (done >= to || frozen) {  // reheat: back to the initial temperature, from the best set
        while (done >= to) to = std::min(1.0, to + part);
        from = done;
        ++cycle;
        idle_ = 0;
        adopt(best_.set, best_.score, &best_.directions);
      }
      const double tau = temperature_fraction(options_.cooling, (done - from) / (to - from), options_.final_ratio,
                                              options_.ingber_dimensions);
      move(initial_temperature_ * tau, tau);
      if (moves_ % 32 == 0) report(done, cycle, initial_temperature_ * tau);
    }
  }

  void report(double done, int cycle, double temperature) const {
    if (!report_) return;
    Progress progress;
    // The share of whichever budget binds first (evaluations, moves or time), in percent.
    progress.done = 100.0 * std::min(1.0, done);
    progress.total = 100.0;
    progress.unit = "percent of the budget";
    progress.evaluations = evaluations_;
    progress.seconds = clock_.seconds();
    if (best_score_) {
      progress.best = best_score_->value;
      progress.best_force_closure = best_score_->resists;
    }
    char detail[100];
    std::snprintf(detail, sizeof detail, "cycle %d, %lld moves, T %.3g", cycle + 1, moves_, temperature);
    progress.detail = detail;
    report_(progress);
  }

  const Problem& problem_;
  const AnnealOptions& options_;
  const Termination& termination_;
  const long long budget_;
  const Stopwatch& clock_;
  Rng rng_;
  ReplacementDraw draw_;
  SupportBounds bounds_;
  const bool bounding_;
  ScoreMemory memory_;

  std::vector<int> members_;  // the current set, in position order
  std::vector<char> in_set_;  // by element id
  Score score_;
  Eigen::MatrixXd member_supports_;  // one column per member, along the bounds' directions
  Eigen::VectorXd incoming_supports_;

  Evaluated best_;
  std::optional<Score> best_score_;  // also a warm start's, which best_ may not hold
  std::vector<TracePoint> trace_;
  double reach_ = 0.0;  // the radius of a move at full reach
  double initial_temperature_ = 0.0;
  long long evaluations_ = 0, pruned_ = 0, moves_ = 0;
  long long start_evaluations_ = 0, start_moves_ = 0;
  int idle_ = 0;  // moves in a row that evaluated nothing
  double start_seconds_ = 0.0;
  ProgressReport report_;
};

bool is_named_init(const std::string& init) { return init == "paper" || init == "swap"; }

}  // namespace

const SettingsDeclaration<AnnealOptions>& AnnealOptions::declaration() {
  static const auto declared = [] {
    constexpr double kUnbounded = std::numeric_limits<double>::infinity();
    SettingsDeclaration<AnnealOptions> declaring;
    declaring
        .text("init", &AnnealOptions::init,
              "the set the chain begins with: paper (the first m elements of the farthest-point sequence from "
              "the element closest to the centroid), swap (the swap's result, which may spend up to half the "
              "budget) or m element ids (3,17,42)")
        .choice("cooling", &AnnealOptions::cooling, cooling_names(),
                "how the temperature falls over a cycle: geometric (the same factor every move) or ingber "
                "(T0 exp(-c k^(1/D)), very fast annealing as in GraspIt!)")
        .integer("ingber-dimensions", &AnnealOptions::ingber_dimensions, 1, 64,
                 "Ingber's D, for --cooling ingber: the larger, the steeper the first fall and the longer the "
                 "cold tail")
        .number("initial-temperature", &AnnealOptions::initial_temperature, 0.0, kUnbounded,
                "the temperature of the first move, in units of the score; 0 sets it from sampled moves")
        .number("initial-acceptance", &AnnealOptions::initial_acceptance, 0.01, 0.99,
                "the probability of accepting, at the start, a worsening move of the average size among the "
                "sampled moves")
        .only_with("initial-temperature", {"0"}, "which is given")
        .integer("temperature-samples", &AnnealOptions::temperature_samples, 1, 100000,
                 "moves from the initial set evaluated to set the initial temperature (at most a tenth of the "
                 "budget)")
        .only_with("initial-temperature", {"0"}, "which is given")
        .number("final-ratio", &AnnealOptions::final_ratio, 1e-12, 1.0,
                "the temperature at the end of each cycle, over the initial temperature")
        .integer("reheats", &AnnealOptions::reheats, 0, 1000,
                 "times the temperature goes back up to the initial one, from the best set so far; the budget "
                 "is split into reheats + 1 equal cycles")
        .integer("frozen-moves", &AnnealOptions::frozen_moves, 0, 1000000000,
                 "moves in a row that evaluate nothing (every set reached is known or refused) after which the "
                 "chain is frozen and reheats from the best set, cooling again over what is left of its cycle; 0 "
                 "never")
        .integer("move-candidates", &AnnealOptions::move_candidates, 1, 64,
                 "moves drawn for each move made: the one whose support-value bound is largest is tried")
        .integer("near-choices", &AnnealOptions::near_choices, 1, 1000000,
                 "the fewest candidates a near move chooses among: when the radius holds fewer, the nearest "
                 "ones beyond it")
        .number("global-moves", &AnnealOptions::global_moves, 0.0, 1.0,
                "the probability that a replacement comes from anywhere among the candidates rather than from "
                "near the member it replaces")
        .integer("evaluations-per-candidate", &AnnealOptions::evaluations_per_candidate, 1LL, 1000000LL,
                 "the evaluation budget when --max-evaluations is not given: this many per candidate, at most " +
                     std::to_string(AnnealSolver::kDefaultBudgetCap) + " in all");
    declare_path_settings(declaring, &AnnealOptions::distance, &AnnealOptions::neighborhood,
                          "how far a move reaches, and the farthest-point sequence of --init paper");
    declaring.flag("prune", &AnnealOptions::prune,
                   "evaluate every move instead of refusing, unevaluated, those whose support-value bound lies below "
                   "the acceptance threshold drawn for them");
    return declaring;
  }();
  return declared;
}

void AnnealOptions::validate() const {
  declaration().validate(*this);
  if (is_named_init(init) || element_id_list(init)) return;
  throw std::invalid_argument("--init: '" + init + "' is not valid (expected paper, swap or a comma list of element ids)");
}

long long AnnealSolver::default_budget(const Problem& problem) const {
  return std::min(kDefaultBudgetCap,
                  options_.evaluations_per_candidate * static_cast<long long>(problem.candidates().size()));
}

Result AnnealSolver::search(const Problem& problem, const Termination& termination) {
  const Stopwatch clock;
  const long long budget = termination.max_evaluations.value_or(default_budget(problem));
  const auto& candidates = problem.candidates();
  const int reach_from = closest_element(problem.model(), candidates, problem.model().centroid());

  Annealer annealer(problem, options_, termination, budget, run_settings().seed, clock,
                    [this](const Progress& progress) { report_progress(progress); });
  std::vector<int> initial;
  std::string start = "paper";
  int start_element = -1;
  if (const auto ids = element_id_list(options_.init)) {
    initial = initial_set(problem, *ids);
    start = "init";
  } else if (options_.init == "swap") {
    // The swap first, on at most half of each budget; the annealing goes on from its result.
    Termination half = termination;
    half.max_evaluations = std::max(1LL, budget / 2);
    if (termination.time_limit) half.time_limit = *termination.time_limit / 2;
    // Through the registry, as any front end names a solver: no solver includes another's header.
    const ParamMap swap = {{"distance", to_string(options_.distance)},
                           {"neighborhood", to_string(options_.neighborhood)},
                           {"prune", options_.prune ? "true" : "false"}};
    const Result warm = make_solver("swap", swap, run_settings())->solve(problem, half);
    if (warm.elements.empty()) throw std::logic_error("the swap of --init swap chose no set");
    initial = warm.elements;
    annealer.carry(warm.evaluations, warm.trace);
    start = "swap";
  } else {
    start_element = reach_from;
    const ElementGraph graph(problem.model(), options_.neighborhood, options_.distance);
    initial = farthest_point_order(graph, candidates, start_element, problem.points());
  }

  const Status status = annealer.run(initial, reach_from);
  Result result = annealer.result(name());
  result.status = status;
  result.seed = run_settings().seed;
  result.start = start;
  result.start_element = start_element;
  result.seconds = clock.seconds();
  return result;
}

}  // namespace holdfast
