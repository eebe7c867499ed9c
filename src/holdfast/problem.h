// A fixturing problem: which model, how contacts behave, how many points, which measure, which
// elements may be chosen. Solvers see the kernel only through it.
#pragma once

#include "holdfast/contact.h"
#include "holdfast/model.h"
#include "holdfast/name_table.h"
#include "holdfast/quality.h"
#include "holdfast/wrench.h"

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace holdfast {

// How sets that are not force closure rank among themselves. Force-closure sets always rank
// above them.
enum class NonClosureRanking {
  signed_q1,  // by signed Q1 (minus the distance to force closure), so a search can climb
  zero,       // all equal, as in the paper (every such set counts as quality 0)
};
const NameTable<NonClosureRanking>& nonclosure_ranking_names();
std::string to_string(NonClosureRanking ranking);
NonClosureRanking nonclosure_ranking_from_string(const std::string& name);

// How good a set is for a search. Compare with is_better().
struct Score {
  // The set resists what the measure asks, and beats every set that does not: every wrench
  // (force closure) under q1 and q2, every task wrench (task factor > 0) under task.
  bool resists = false;
  double value = 0.0;  // the measure for sets that resist, else per NonClosureRanking
};

// Relative margin within which two qualities count as equal: rounding, not a better set.
constexpr double kQualityTolerance = 1e-12;

// Margin, relative to the largest wrench norm, by which a pruning bound is widened.
constexpr double kBoundMargin = 4e-15;

// True when `a` is strictly better than `b` by more than rounding.
bool is_better(const Score& a, const Score& b);

class Problem {
 public:
  // `candidates` empty = every element, ascending. `reported`: what a result reports (ball_only:
  // Q1 alone, Q2 and Q3 absent; not with the measure Q2). Throws std::invalid_argument (or
  // InputError) naming a bad setting: an id out of range or repeated, points < 1 or > candidates, ...
  Problem(std::shared_ptr<const Model> model, const ContactSettings& contact, int points,
          Measure measure = Measure::q1, std::vector<int> candidates = {},
          NonClosureRanking ranking = NonClosureRanking::signed_q1, Kernel kernel = Kernel::fast,
          QualityParts reported = QualityParts::all);

  const Model& model() const { return *model_; }
  const ContactSettings& contact_settings() const { return wrenches_->settings(); }
  const TorqueFrame& frame() const { return wrenches_->frame(); }
  int points() const { return points_; }
  Measure measure() const { return measure_; }
  NonClosureRanking ranking() const { return ranking_; }
  // In the order given (the manual sampling order); every element ascending by default.
  const std::vector<int>& candidates() const { return candidates_; }
  bool all_elements_are_candidates() const { return all_candidates_; }
  const WrenchTable& wrenches() const { return *wrenches_; }
  Kernel kernel() const { return evaluator_.kernel(); }
  ForceNorm force_norm() const { return contact_settings().force_norm; }
  QualityParts reported() const { return reported_; }

  // Counted evaluation of a set of element ids, computing what the measure needs; `directions`
  // (optional) receives the set's critical directions (see compute_quality). A set the linf
  // kernel cannot evaluate (UnevaluableSet, linf_quality.h) is counted in unevaluable_sets() and
  // scores as a set that does not resist with signed Q1 0; report() still refuses it.
  // `count`, when given, is incremented as well: the own count of a walk or a thread, which the
  // problem's total (shared by every thread) cannot give.
  Quality evaluate(const std::vector<int>& elements, Directions* directions = nullptr,
                   long long* count = nullptr) const;
  // The reported measures of a chosen set, for the result (not counted).
  Quality report(const std::vector<int>& elements) const { return evaluator_.report(elements, reported_); }
  // The same for contacts anywhere on the surface (moved off the element centres; unit inward
  // normals): wrenches built for these contacts alone, with the problem's contact settings and
  // torque frame, through the problem's kernel; counted like evaluate(). The contacts are taken in a canonical order (host
  // element, then point, then normal), so any order gives bit-identical qualities, and the
  // element centres give exactly what evaluate() gives for their elements.
  Quality evaluate_contacts(const std::vector<Contact>& contacts, Directions* directions = nullptr,
                            long long* count = nullptr) const;
  // The reported measures of such contacts, for the result (not counted).
  Quality report_contacts(const std::vector<Contact>& contacts) const;
  Score score(const Quality& quality) const;
  // Whether a set whose signed Q1 is at most `signed_q1_bound` could still rank strictly above
  // `current` (is_better). False lets a search skip the set without evaluating it; with the
  // measure Q2, which signed Q1 does not bound, it is always true.
  bool may_beat(double signed_q1_bound, const Score& current) const;
  // Whether such a set could rank at least level with `best` (not strictly below it, within
  // kQualityTolerance): what an exhaustive search that breaks ties by rank must keep looking at.
  bool may_reach(double signed_q1_bound, const Score& best) const;
  // The largest score value (measure Q1) of a set whose signed Q1 is at most `signed_q1_bound`:
  // the bound widened by kBoundMargin for rounding, and at least 0 under the paper's ranking,
  // where every set that is not force closure scores 0. For searches that compare a bound with
  // a threshold of their own rather than with a score.
  double value_bound(double signed_q1_bound) const;
  // Every counted evaluation so far, of element sets and of contacts.
  long long evaluations() const {
    return evaluator_.evaluations() + contact_evaluations_.load(std::memory_order_relaxed);
  }
  // Evaluations so far that met a set the kernel cannot evaluate (counted in evaluations() too).
  long long unevaluable_sets() const { return unevaluable_.load(std::memory_order_relaxed); }

 private:
  Quality contact_quality(const std::vector<Contact>& contacts, QualityParts parts, Directions* directions) const;
  Quality unevaluable(Directions* directions) const;

  std::shared_ptr<const Model> model_;
  std::shared_ptr<const WrenchTable> wrenches_;
  Evaluator evaluator_;
  mutable std::atomic<long long> contact_evaluations_{0};
  mutable std::atomic<long long> unevaluable_{0};
  int points_;
  Measure measure_;
  std::vector<int> candidates_;
  bool all_candidates_;
  NonClosureRanking ranking_;
  QualityParts reported_;
};

}  // namespace holdfast
