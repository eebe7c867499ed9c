#include "exhaustive/exhaustive.h"

#include "registry.h"

#include <holdfast/parallel.h>
#include <holdfast/random.h>
#include <holdfast/support_bound.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace holdfast {
namespace {

// Exact order of scores (force closure first, then value): survival under the tie margin is
// monotone in it, which is what the staircase below relies on.
bool exactly_greater(const Score& a, const Score& b) {
  if (a.resists != b.resists) return a.resists;
  return a.value > b.value;
}

struct Entry {
  std::uint64_t rank;  // lexicographic rank of the subset
  Score score;
  std::vector<int> set;
};

// Feeds subsets in rank order; keeps, of all subsets within the tie margin of the best so far,
// the one of lowest rank. Only entries that could still become that one are kept: each kept
// entry scores strictly higher than the kept entries before it (a "staircase").
class Staircase {
 public:
  void feed(Entry entry) {
    if (!entries_.empty() && !exactly_greater(entry.score, entries_.back().score)) {
      // An earlier entry scores at least as high: it survives whenever this one would.
      return;
    }
    entries_.push_back(std::move(entry));
    const Score& best = entries_.back().score;
    std::size_t first_alive = 0;
    while (is_better(best, entries_[first_alive].score)) ++first_alive;
    entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(first_alive));
  }
  std::vector<Entry>& entries() { return entries_; }
  const Entry* winner() const { return entries_.empty() ? nullptr : &entries_.front(); }

 private:
  std::vector<Entry> entries_;
};

}  // namespace

std::uint64_t binomial(std::uint64_t n, std::uint64_t k) {
  if (k > n) return 0;
  k = std::min(k, n - k);
  std::uint64_t result = 1;
  for (std::uint64_t i = 1; i <= k; ++i) {
    // result * (n - k + i) / i stays exact: result is C(n - k + i - 1, i - 1).
    const std::uint64_t factor = n - k + i;
    const std::uint64_t g = std::gcd(result, i);
    const std::uint64_t reduced = result / g, divisor = i / g;
    if (reduced > std::numeric_limits<std::uint64_t>::max() / (factor / divisor)) {
      return std::numeric_limits<std::uint64_t>::max();
    }
    result = reduced * (factor / divisor);
  }
  return result;
}

const SettingsDeclaration<ExhaustiveOptions>& ExhaustiveOptions::declaration() {
  static const auto declared =
      SettingsDeclaration<ExhaustiveOptions>()
          .integer("max-subsets", &ExhaustiveOptions::max_subsets, std::uint64_t{1},
                   std::numeric_limits<std::uint64_t>::max(),
                   "refuse problems with more m-subsets than N (they would run for hours)")
          .flag("prune", &ExhaustiveOptions::prune,
                "evaluate every subset instead of branch and bound (from a swap result, skipping the subsets "
                "whose support-value bound cannot reach the best known set); the optimum, ties included, is "
                "the same either way");
  return declared;
}

namespace {

// Support values of every candidate along the bounding directions (one column per candidate
// position, one row per direction), and their suffix maxima: suffix(k, p) is the largest
// support along direction k of the candidates at positions p and after.
struct SupportTable {
  Eigen::MatrixXd values;
  Eigen::MatrixXd suffix;
  Eigen::MatrixXd candidate_wrenches;  // the candidates' cone edges side by side, in position order
};

SupportTable support_table(const Problem& problem, const std::vector<int>& candidates, const Directions& directions,
                           long long& bound_evaluations) {
  SupportBounds bounds(problem.wrenches());
  bounds.set_directions(directions);
  SupportTable table;
  bounds.contact_supports(candidates, table.values);
  bound_evaluations += bounds.bound_evaluations();
  const Eigen::Index n = table.values.cols(), k = table.values.rows();
  table.suffix.resize(k, n + 1);
  table.suffix.col(n).setConstant(-std::numeric_limits<double>::infinity());
  for (Eigen::Index p = n - 1; p >= 0; --p) table.suffix.col(p) = table.values.col(p).cwiseMax(table.suffix.col(p + 1));
  problem.wrenches().gather(candidates, table.candidate_wrenches);
  return table;
}

// Directions to bound with: the incumbent's critical directions, and a fixed spread of random
// ones (seeded, so every run bounds alike), since any unit direction bounds every set.
Directions bounding_directions(const Directions& incumbent, int dimension) {
  Directions directions = incumbent;
  Rng rng(0x5eed);
  while (directions.size() < 96) {
    Eigen::VectorXd u(dimension);
    for (int r = 0; r < dimension; ++r) u(r) = rng.uniform() + rng.uniform() + rng.uniform() - 1.5;
    if (u.norm() > 1e-3) directions.push_back(u.normalized());
  }
  return directions;
}

// One improvement found inside a chunk, kept to build the solve's trace in rank order.
struct Improvement {
  std::uint64_t rank;
  Score score;
  long long evaluations;  // the chunk's own, when it was found
  double seconds;
};

struct ChunkOutcome {
  std::vector<Entry> staircase;
  std::vector<Improvement> improvements;
  long long evaluations = 0, pruned = 0, bound_evaluations = 0;
  std::uint64_t covered = 0;  // subsets evaluated or ruled out
  bool complete = false;
};

// The subsets of one chunk (all m-subsets with a given prefix of positions), depth first in
// lexicographic order, whole subtrees ruled out where the bound from the chosen positions and
// the suffix maxima of the rest shows they cannot reach the best known score.
class ChunkSearch {
 public:
  ChunkSearch(const Problem& problem, const std::vector<int>& candidates, const SupportTable* table,
              std::optional<Score> incumbent, const Termination& termination, const Stopwatch& clock,
              const std::function<long long()>& solve_evaluations)
      : problem_(problem),
        candidates_(candidates),
        table_(table),
        best_(incumbent),
        termination_(termination),
        clock_(clock),
        solve_evaluations_(solve_evaluations),
        n_(static_cast<int>(candidates.size())),
        m_(problem.points()) {}

  ChunkOutcome run(const std::vector<int>& prefix, std::uint64_t first_rank) {
    positions_.assign(m_, 0);
    set_.assign(m_, 0);
    rank_ = first_rank;
    const int k = table_ ? static_cast<int>(table_->values.rows()) : 0;
    heights_.assign(m_ + 1, Eigen::VectorXd::Constant(k, -std::numeric_limits<double>::infinity()));
    for (std::size_t d = 0; d < prefix.size(); ++d) choose(static_cast<int>(d), prefix[d]);
    outcome_.complete = descend(static_cast<int>(prefix.size()), prefix.empty() ? 0 : prefix.back() + 1);
    outcome_.staircase = std::move(staircase_.entries());
    return std::move(outcome_);
  }

 private:
  void choose(int depth, int position) {
    positions_[depth] = position;
    set_[depth] = candidates_[position];
    if (table_) heights_[depth + 1] = heights_[depth].cwiseMax(table_->values.col(position));
  }

  // A set just evaluated and found wanting is weak along its critical direction, and so are most
  // sets that keep the contacts supporting it: the next leaves (which differ in the last
  // position) are bounded along the last kLearned such directions too.
  static constexpr int kLearned = 16;

  // SupportBounds::contact_supports computes the same heights contact by contact for its stored
  // directions; here one new direction meets every candidate at once, in one product with the
  // gathered candidate wrenches, at every leaf found wanting.
  void learn(const Eigen::VectorXd& direction) {
    if (learned_.cols() == 0) learned_.resize(kLearned, n_);
    const int edges = problem_.wrenches().edges_per_contact();
    heights_row_.noalias() = direction.transpose() * table_->candidate_wrenches;
    for (int p = 0; p < n_; ++p) {
      learned_(next_learned_, p) = heights_row_.segment(static_cast<Eigen::Index>(p) * edges, edges).maxCoeff();
    }
    next_learned_ = (next_learned_ + 1) % kLearned;
    learned_count_ = std::min(learned_count_ + 1, kLearned);
    ++outcome_.bound_evaluations;
  }

  // The leaf's bound along the learned directions (infinite before any is learned).
  double learned_bound() {
    double bound = std::numeric_limits<double>::infinity();
    if (learned_count_ == 0) return bound;
    ++outcome_.bound_evaluations;
    for (int k = 0; k < learned_count_; ++k) {
      double height = -std::numeric_limits<double>::infinity();
      for (int d = 0; d < m_; ++d) height = std::max(height, learned_(k, positions_[d]));
      bound = std::min(bound, height);
    }
    return bound;
  }

  // The bound on every subset that completes positions_[0..depth] from positions after
  // positions_[depth]; at a leaf (depth = m - 1), the bound of the subset itself.
  double bound(int depth) {
    ++outcome_.bound_evaluations;
    const int next = positions_[depth] + 1;
    if (depth == m_ - 1) return heights_[depth + 1].minCoeff();
    return heights_[depth + 1].cwiseMax(table_->suffix.col(next)).minCoeff();
  }

  bool descend(int depth, int from) {
    for (int p = from; p <= n_ - (m_ - depth); ++p) {
      choose(depth, p);
      const std::uint64_t below = binomial(n_ - p - 1, m_ - depth - 1);  // subsets in this subtree
      if (table_ && best_ && !problem_.may_reach(bound(depth), *best_)) {
        outcome_.pruned += static_cast<long long>(below);
        outcome_.covered += below;
        rank_ += below;
        continue;
      }
      if (depth < m_ - 1) {
        if (!descend(depth + 1, p + 1)) return false;
        continue;
      }
      if (table_ && best_ && !problem_.may_reach(learned_bound(), *best_)) {
        ++outcome_.pruned;
        ++outcome_.covered;
        ++rank_;
        continue;
      }
      if (outcome_.evaluations % 64 == 63 &&
          (stop_ = termination_.budget_exhausted(solve_evaluations_(), clock_.seconds()))) {
        return false;
      }
      Directions directions;
      const Score score =
          problem_.score(problem_.evaluate(set_, table_ ? &directions : nullptr, &outcome_.evaluations));
      if (!best_ || is_better(score, *best_)) {
        best_ = score;
        outcome_.improvements.push_back({rank_, score, outcome_.evaluations, clock_.seconds()});
      } else if (table_ && score.resists && !directions.empty()) {
        learn(directions.front());  // sets that are not force closure cost little to evaluate
      }
      staircase_.feed({rank_, score, set_});
      ++rank_;
      ++outcome_.covered;
    }
    return true;
  }

 public:
  std::optional<Status> stop_;  // the budget limit that cut the chunk short

 private:
  const Problem& problem_;
  const std::vector<int>& candidates_;
  const SupportTable* table_;
  std::optional<Score> best_;
  const Termination& termination_;
  const Stopwatch& clock_;
  const std::function<long long()>& solve_evaluations_;
  int n_, m_;
  std::vector<int> positions_, set_;
  std::vector<Eigen::VectorXd> heights_;  // heights_[d]: the largest support of the first d positions
  Eigen::MatrixXd learned_;  // support of each candidate position along each learned direction
  Eigen::RowVectorXd heights_row_;
  int next_learned_ = 0, learned_count_ = 0;
  std::uint64_t rank_ = 0;
  Staircase staircase_;
  ChunkOutcome outcome_;
};

// The rank (lexicographic, among all m-subsets of n) of the first subset with this prefix.
std::uint64_t first_rank_with_prefix(const std::vector<int>& prefix, int n, int m) {
  std::uint64_t rank = 0;
  int next = 0;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    for (; next < prefix[i]; ++next) rank += binomial(n - next - 1, m - static_cast<int>(i) - 1);
    ++next;
  }
  return rank;
}

}  // namespace

namespace {

void refuse_too_many_subsets(int n, int m, std::uint64_t limit) {
  const std::uint64_t total = binomial(n, m);
  if (total <= limit) return;
  const std::string count =
      total == std::numeric_limits<std::uint64_t>::max() ? "more than 1.8e19" : std::to_string(total);
  throw std::invalid_argument("exhaustive search over C(" + std::to_string(n) + ", " + std::to_string(m) + ") = " +
                              count + " subsets exceeds the limit of " + std::to_string(limit) +
                              "; choose fewer candidates (--candidates), a coarser model (--refine), or raise "
                              "--max-subsets");
}

// The first best set, which makes the bounds bite, and the table of bounds built around it.
struct Incumbent {
  Score score;
  Entry entry;  // at its rank, so that a search cut short still returns it
  TracePoint found;
  std::unique_ptr<SupportTable> table;
};

// The paper's swap on one thread (its evaluations counted with the search's), or nothing when
// the search is not bounded.
std::optional<Incumbent> find_incumbent(const Problem& problem, const std::vector<int>& candidates,
                                        const Termination& termination, RunSettings run, const Stopwatch& clock,
                                        long long evaluations_at_start, long long& bound_evaluations) {
  run.threads = 1;
  const Result start = make_solver("swap", {}, run)->solve(problem, termination);
  bound_evaluations += start.bound_evaluations;
  if (start.elements.empty()) return std::nullopt;
  Directions directions;
  Incumbent incumbent;
  incumbent.score = problem.score(problem.evaluate(start.elements, &directions));
  std::vector<int> positions;
  for (int e : start.elements) {
    positions.push_back(static_cast<int>(std::lower_bound(candidates.begin(), candidates.end(), e) - candidates.begin()));
  }
  const int n = static_cast<int>(candidates.size());
  incumbent.entry = Entry{first_rank_with_prefix(positions, n, problem.points()), incumbent.score, start.elements};
  incumbent.found = {clock.seconds(), problem.evaluations() - evaluations_at_start, incumbent.score.resists,
                     incumbent.score.value};
  incumbent.table = std::make_unique<SupportTable>(support_table(
      problem, candidates, bounding_directions(directions, problem.wrenches().wrench_dimension()), bound_evaluations));
  return incumbent;
}

// Chunks: every prefix of min(2, m - 1) positions, in rank order, so that each is a subtree
// searched on its own (with its own improving best) whatever thread takes it.
std::vector<std::vector<int>> chunk_prefixes(int n, int m) {
  const int prefix_length = std::min(2, m - 1);
  std::vector<std::vector<int>> prefixes;
  std::vector<int> prefix(prefix_length);
  std::function<void(int, int)> enumerate = [&](int depth, int from) {
    if (depth == prefix_length) {
      prefixes.push_back(prefix);
      return;
    }
    for (int p = from; p <= n - (m - depth); ++p) {
      prefix[depth] = p;
      enumerate(depth + 1, p + 1);
    }
  };
  enumerate(0, 0);
  return prefixes;
}

// The chunks in rank order: the winner, the counts and the trace do not depend on the order the
// chunks finished in. A trace point counts the evaluations of every chunk before it. The
// incumbent joins at its rank: a complete search evaluates it there again, so the winner is
// unchanged, and a search cut short returns at least the incumbent.
void merge_chunks(std::vector<ChunkOutcome>& outcomes, const std::optional<Incumbent>& incumbent,
                  long long evaluations_before_chunks, const Problem& problem, Result& result) {
  std::vector<Entry> entries;
  if (incumbent) entries.push_back(incumbent->entry);
  for (auto& outcome : outcomes) {
    for (auto& entry : outcome.staircase) entries.push_back(std::move(entry));
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.rank < b.rank; });
  Staircase merged;
  for (auto& entry : entries) merged.feed(std::move(entry));
  if (const Entry* winner = merged.winner()) {
    result.elements = winner->set;
    result.quality = problem.report(result.elements);
  }

  std::optional<Score> best;
  if (incumbent) {
    best = incumbent->score;
    result.trace.push_back(incumbent->found);
  }
  long long evaluations_so_far = evaluations_before_chunks;
  for (const auto& outcome : outcomes) {
    for (const Improvement& improvement : outcome.improvements) {
      if (best && !is_better(improvement.score, *best)) continue;
      best = improvement.score;
      result.trace.push_back({improvement.seconds, evaluations_so_far + improvement.evaluations,
                              improvement.score.resists, improvement.score.value});
    }
    evaluations_so_far += outcome.evaluations;
    result.pruned += outcome.pruned;
    result.bound_evaluations += outcome.bound_evaluations;
  }
}

}  // namespace

Result ExhaustiveSolver::search(const Problem& problem, const Termination& termination) {
  std::vector<int> candidates = problem.candidates();
  std::sort(candidates.begin(), candidates.end());
  const int n = static_cast<int>(candidates.size());
  const int m = problem.points();
  refuse_too_many_subsets(n, m, options_.max_subsets);
  const std::uint64_t total = binomial(n, m);

  const Stopwatch clock;
  const long long evaluations_at_start = problem.evaluations();
  const std::function<long long()> solve_evaluations = [&] { return problem.evaluations() - evaluations_at_start; };
  Result result;
  result.solver = name();
  result.seed = run_settings().seed;

  // Only a Q1 search can be bounded (signed Q1 bounds say nothing of the volume).
  std::optional<Incumbent> incumbent;
  // The subtree bound is the largest support of a subset's contacts, an L1 bound; under L-infinity
  // (a sum of the m largest) none is kept yet, so every subset is evaluated.
  if (options_.prune && problem.measure() == Measure::q1 && problem.force_norm() == ForceNorm::l1 && m < n) {
    incumbent = find_incumbent(problem, candidates, termination, run_settings(), clock, evaluations_at_start,
                               result.bound_evaluations);
  }
  const SupportTable* table = incumbent ? incumbent->table.get() : nullptr;
  const std::optional<Score> first_best = incumbent ? std::optional<Score>(incumbent->score) : std::nullopt;
  const long long evaluations_before_chunks = solve_evaluations();

  const std::vector<std::vector<int>> prefixes = chunk_prefixes(n, m);
  const unsigned thread_count =
      static_cast<unsigned>(std::min<std::size_t>(run_settings().thread_count(), prefixes.size()));
  std::vector<ChunkOutcome> outcomes(prefixes.size());
  std::atomic<std::uint64_t> covered{0};
  std::mutex mutex;  // guards `stopped` and progress
  std::optional<Status> stopped;
  double last_progress = 0.0;
  auto report = [&](std::uint64_t done) {
    const double now = clock.seconds();
    if (now - last_progress < 0.2) return;
    last_progress = now;
    Progress progress;
    progress.done = static_cast<double>(done);
    progress.total = static_cast<double>(total);
    progress.unit = "subsets";
    progress.evaluations = solve_evaluations();
    progress.seconds = now;
    report_progress(progress);
  };
  parallel_for(prefixes.size(), static_cast<int>(thread_count), [&](std::size_t c) {
    // Once spent, a budget stays spent: every chunk not begun is skipped.
    if (const auto stop = termination.budget_exhausted(solve_evaluations(), clock.seconds())) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!stopped) stopped = stop;
      return;
    }
    ChunkSearch search(problem, candidates, table, first_best, termination, clock, solve_evaluations);
    outcomes[c] = search.run(prefixes[c], first_rank_with_prefix(prefixes[c], n, m));
    const std::uint64_t done = covered.fetch_add(outcomes[c].covered) + outcomes[c].covered;
    std::lock_guard<std::mutex> lock(mutex);
    if (search.stop_ && !stopped) stopped = search.stop_;
    report(done);
  });

  merge_chunks(outcomes, incumbent, evaluations_before_chunks, problem, result);
  result.status = stopped.value_or(Status::proved_optimal);
  result.evaluations = solve_evaluations();
  result.visits = result.evaluations;
  result.seconds = clock.seconds();
  return result;
}

}  // namespace holdfast
