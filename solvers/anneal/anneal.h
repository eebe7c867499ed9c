// anneal: simulated annealing over m-subsets of the candidates.
//
// A move replaces one member, chosen uniformly, by a candidate outside the set: with probability
// global-moves from anywhere among the candidates, otherwise from the member's neighbourhood on
// the element graph within a radius drawn from Ingber's generating distribution at the current
// temperature (schedule.h), so that the reach of the moves shrinks as the temperature falls
// (near-choices candidates at least). Of move-candidates moves drawn so, the one whose
// support-value bound (support_bound.h, free of evaluations) is largest is tried: with the few
// evaluations a search affords, the draws are aimed where the bounds leave room.
// A move is accepted by the Metropolis rule on the energy E = the score's value: Q1 (or Q2) for
// force-closure sets, which are positive, and for the others their signed Q1, minus their
// distance to force closure, or 0 under --rank-nonclosure zero. So E orders sets as is_better
// does: a search can climb from a set that is not force closure, and a move from force closure
// out of it costs its quality plus the distance it falls short, continuously with Q1.
//
// The initial temperature makes a worsening move of the average size seen in a few sampled moves
// from the initial set accepted with probability initial-acceptance, unless it is given. The
// temperature falls to final-ratio times the initial one over a cycle, geometrically or by
// Ingber's schedule; with reheats, the run is split into that many more cycles, each reheated to
// the initial temperature from the best set so far. A chain that is frozen (frozen-moves moves
// in a row evaluated nothing: every set it reaches is known or refused) reheats from the best
// set too, cooling again over what is left of its cycle, so that the budget is spent on new
// sets rather than on a local optimum whose neighbours are all known. The schedule follows the budget: the
// evaluations (--max-evaluations, or evaluations-per-candidate times the candidates up to
// kDefaultBudgetCap), the time
// (--time-limit), or the moves (kMovesPerEvaluation per evaluation, for moves that cost none),
// whichever is furthest spent.
//
// Moves cost no evaluation when they are answered from memory (a set evaluated before) or ruled
// out by a support-value bound (support_bound.h): the Metropolis threshold is drawn before the
// trial is looked at, and a trial whose bound lies below it would be refused anyway.
//
// Seeded and reproducible: one random stream (from the run's seed), one thread; the result is the
// best set ever evaluated, with the trace of its improvements.
#pragma once

#include "anneal/schedule.h"

#include <holdfast/declared_solver.h>
#include <holdfast/element_graph.h>
#include <holdfast/model.h>

#include <string>
#include <vector>

namespace holdfast {

struct AnnealOptions {
  // paper: the first m elements of the deterministic farthest-point sequence from the element
  // closest to the centroid; swap: the swap's result (its evaluations count in the budget, up to
  // half of it); or m element ids ("3,17,42").
  std::string init = "paper";
  Cooling cooling = Cooling::geometric;
  int ingber_dimensions = 4;         // Ingber's D
  double initial_temperature = 0.0;  // 0: from sampled moves
  double initial_acceptance = 0.5;   // of a worsening move of average size, at the start
  int temperature_samples = 20;      // moves sampled from the initial set for it (a tenth of the budget at most)
  double final_ratio = 1e-3;         // the temperature at the end of a cycle, over the initial one
  int reheats = 0;
  int frozen_moves = 50;      // idle moves after which a frozen chain reheats; 0 = never
  int move_candidates = 16;   // drawn per move, the most promising by its bound tried
  int near_choices = 1;       // a near move chooses among at least this many candidates
  double global_moves = 0.1;  // probability that a replacement comes from anywhere
  long long evaluations_per_candidate = 50;  // the default budget, without --max-evaluations
  DistanceKind distance = DistanceKind::euclidean;
  Neighborhood neighborhood = Neighborhood::extended;
  bool prune = true;  // rule moves out by support-value bounds before evaluating them

  static const SettingsDeclaration<AnnealOptions>& declaration();
  // Throws std::invalid_argument naming a bad value.
  void validate() const;
};

class AnnealSolver : public DeclaredSolver<AnnealSolver, AnnealOptions> {
 public:
  static constexpr const char* kId = "anneal";
  static constexpr const char* kSummary = "simulated annealing over m-subsets of the candidates";
  static constexpr bool kDeterministic = false;  // every move is drawn from the seed
  static std::vector<Limit> honoured_limits() { return {Limit::target, Limit::max_evaluations, Limit::time_limit}; }

  // A cycle also ends after this many moves per evaluation of its budget, so that a run whose
  // moves all come free (from memory or ruled out) still ends.
  static constexpr double kMovesPerEvaluation = 10.0;

  // The default budget (without --max-evaluations) is at most this many evaluations: it binds
  // past kDefaultBudgetCap / evaluations-per-candidate candidates (400 at the default 50), so
  // that a large scan ends in tens of seconds rather than an hour; smaller models keep 50 per
  // candidate, and with them every committed report.
  static constexpr long long kDefaultBudgetCap = 20000;

  explicit AnnealSolver(AnnealOptions options = {}, RunSettings run = {}) : DeclaredSolver(std::move(options), run) {}

  // The evaluation budget of a run without --max-evaluations on `problem`:
  // evaluations-per-candidate x the candidates, at most kDefaultBudgetCap.
  long long default_budget(const Problem& problem) const;

 protected:
  // Throws std::invalid_argument for a limit it does not honour, or an --init set that is not
  // m distinct candidates.
  Result search(const Problem& problem, const Termination& termination) override;
};

}  // namespace holdfast
