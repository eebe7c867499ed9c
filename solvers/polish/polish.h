// polish: continuous refinement of a discrete result with NLopt.
//
// Each contact of the start moves over the surface (surface_walk.h): in 2D along the contour by
// arc length, 1 parameter per contact; in 3D 2 parameters, a displacement in the tangent plane of
// its triangle, walked straight across edges into the neighbours. Parameters are measured in
// units of the size of the contact's host element (segment length, mean edge length of the
// triangle), so one step moves every contact about as far, relative to the elements around it,
// and they are bounded by +-reach. A derivative-free NLopt algorithm maximises the problem's
// score (signed Q1, or Q2 for --measure q2; Problem::score) over them, each evaluation counted
// by Problem::evaluate_contacts. A round ends when NLopt converges (relative change of the
// quality, or of every parameter, below the tolerance); the next round re-anchors the
// parametrisation at the best contacts so far (so contacts may travel further than reach, and
// the first steps are large again) until a round improves nothing or the rounds run out.
//
// The best contacts ever evaluated are returned, and only when strictly better (is_better) than
// the start: polishing never lowers the quality. Nothing is random: NLopt's local algorithms and
// DIRECT-L are deterministic, so a given start always polishes to the same result.
#pragma once

#include <holdfast/declared_solver.h>
#include <holdfast/problem.h>
#include <holdfast/result.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace holdfast {

// The NLopt algorithms polish offers: derivative-free, bound-constrained.
enum class PolishAlgorithm {
  bobyqa,       // LN_BOBYQA: quadratic models in a trust region (Powell)
  cobyla,       // LN_COBYLA: linear models in a trust region (Powell)
  nelder_mead,  // LN_NELDERMEAD
  sbplx,        // LN_SBPLX: Nelder-Mead on subspaces (Rowan's Subplex)
  direct,       // GN_DIRECT_L: global, deterministic, over the whole box of +-reach
};
const NameTable<PolishAlgorithm>& polish_algorithm_names();  // bobyqa, cobyla, nelder-mead, sbplx, direct

struct PolishOptions {
  // Where the solver starts: "swap" (the swap solver's result with its default settings, this
  // run's seed and threads) or element ids "3,17,42". Only for --solver polish: --polish on
  // search starts from the chosen solver's result.
  std::string init = "swap";
  PolishAlgorithm algorithm = PolishAlgorithm::sbplx;
  double step = 0.25;          // NLopt's initial step, in host element sizes (at most reach)
  double reach = 2.0;          // bound of each parameter in a round, in host element sizes
  std::int64_t evaluations = 2000; // evaluations for the whole polishing, all rounds together
  double seconds = 0.0;        // time for the whole polishing; 0 = no limit of its own
  double tolerance = 1e-6;     // NLopt's ftol_rel and, in element sizes, xtol_abs
  std::int64_t rounds = 4;

  // init, polish-algorithm, polish-step, polish-reach, polish-evaluations, polish-seconds,
  // polish-tolerance, polish-rounds.
  static const SettingsDeclaration<PolishOptions>& declaration();
  // Throws std::invalid_argument naming a bad value (--init included, which the declaration
  // takes as text).
  void validate() const;
  // The element ids of init; empty for "swap". Throws std::invalid_argument naming --init.
  std::vector<int> init_elements() const;
};

// The library entry point, for the command line's --polish and the benchmark harness.
// Polishes `start`, a result of any solver on `problem`: its contacts (or, when it has none, its
// elements' centres), each of which must name its host element. Returns a result of solver
// "polish": the polished contacts (on the surface, each with the inward normal of its host
// element) and, ascending, their host elements (repeated when two contacts end on one element),
// every measure of them (Problem::report_contacts), the polishing's own evaluations, seconds and
// trace (its first point the start, at 0 evaluations), and the status: stalled (converged),
// evaluation-limit, time-limit, target-reached or cancelled. When nothing better was found it is
// the start's contacts and quality, unchanged. `termination` bounds the polishing (target,
// evaluations, time, cancel) on top of the options' own budget; walk limits are refused.
Result polish_result(const Problem& problem, const Result& start, const PolishOptions& options,
                     const Termination& termination = {});

// How much polishing raised the problem's score (Problem::score: Q1, Q2 or signed Q1):
// polished minus start, never negative.
double polish_gain(const Problem& problem, const Result& start, const Result& polished);

// A polishing as reported beside its start (search --polish, the harness): result_json of
// `polished`, plus solver, settings (the polish-* settings), gain (polish_gain) and
// gain_relative (the gain over |start score|, null when the start scores 0).
nlohmann::json polish_json(const Problem& problem, const Result& start, const Result& polished,
                           const PolishOptions& options);

// For --polish: moves the polish settings (all of PolishOptions' but init) out of `settings`,
// the flags of a search, and parses them. What is left belongs to the search's solver.
PolishOptions take_polish_settings(ParamMap& settings);

class PolishSolver : public DeclaredSolver<PolishSolver, PolishOptions> {
 public:
  static constexpr const char* kId = "polish";
  static constexpr const char* kSummary =
      "continuous refinement with NLopt: each contact of a discrete result moves over the surface";
  static constexpr bool kDeterministic = false;  // its default start, swap, has a seeded random start
  static std::vector<Limit> honoured_limits() { return {Limit::target, Limit::max_evaluations, Limit::time_limit}; }

  explicit PolishSolver(PolishOptions options = {}, RunSettings run = {}) : DeclaredSolver(std::move(options), run) {}

 protected:
  // The start (init), then polish_result with what is left of the limits. Evaluations, seconds
  // and trace cover both; runs holds the start's result.
  Result search(const Problem& problem, const Termination& termination) override;
};

}  // namespace holdfast
