#include "exhaustive/exhaustive.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

namespace holdfast {
namespace {

constexpr std::uint64_t kChunk = 512;  // subsets a thread takes at a time
constexpr int kMaxThreads = 1024;

// Exact order of scores (force closure first, then value): survival under the tie margin is
// monotone in it, which is what the staircase below relies on.
bool exactly_greater(const Score& a, const Score& b) {
  if (a.force_closure != b.force_closure) return a.force_closure;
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

// The rank-th m-subset of {0..n-1} in lexicographic order.
std::vector<int> unrank(std::uint64_t rank, int n, int m) {
  std::vector<int> subset(m);
  int next = 0;
  for (int i = 0; i < m; ++i) {
    for (;; ++next) {
      const std::uint64_t with_next = binomial(n - next - 1, m - i - 1);
      if (rank < with_next) break;
      rank -= with_next;
    }
    subset[i] = next++;
  }
  return subset;
}

bool next_subset(std::vector<int>& subset, int n) {
  const int m = static_cast<int>(subset.size());
  int i = m - 1;
  while (i >= 0 && subset[i] == n - m + i) --i;
  if (i < 0) return false;
  ++subset[i];
  for (int j = i + 1; j < m; ++j) subset[j] = subset[j - 1] + 1;
  return true;
}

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

void ExhaustiveOptions::validate() const {
  if (max_subsets < 1) throw std::invalid_argument("max-subsets must be >= 1");
  if (threads < 0) throw std::invalid_argument("threads must be >= 0 (0 = all), got " + std::to_string(threads));
  // Far beyond any machine's cores; such a count would only exhaust the system's threads.
  if (threads > kMaxThreads) {
    throw std::invalid_argument("threads must be at most " + std::to_string(kMaxThreads) + ", got " +
                                std::to_string(threads));
  }
}

ParamList ExhaustiveOptions::to_params() const {
  return {{"max-subsets", std::to_string(max_subsets)}, {"threads", std::to_string(threads)},
          {"seed", std::to_string(seed)}};
}

std::vector<std::string> ExhaustiveOptions::setting_names() { return {"max-subsets", "threads", "seed"}; }

ExhaustiveOptions ExhaustiveOptions::from_params(const ParamMap& given) {
  ParamMap params = given;
  ExhaustiveOptions options;
  options.max_subsets = static_cast<std::uint64_t>(
      parse_count_param("max-subsets", take_param(params, "max-subsets", std::to_string(options.max_subsets))));
  const std::string threads = take_param(params, "threads", "0");
  const long long thread_count = threads == "0" ? 0 : parse_count_param("threads", threads);
  if (thread_count > kMaxThreads) {  // before the narrowing to int
    throw std::invalid_argument("threads must be at most " + std::to_string(kMaxThreads) + ", got " + threads);
  }
  options.threads = static_cast<int>(thread_count);
  options.seed = parse_seed_param(take_param(params, "seed", std::to_string(options.seed)));
  reject_unknown_params(params, "exhaustive");
  options.validate();
  return options;
}

ExhaustiveSolver::ExhaustiveSolver(ExhaustiveOptions options) : options_(options) { options_.validate(); }

Result ExhaustiveSolver::solve(const Problem& problem, const Termination& termination) {
  termination.validate();
  std::vector<int> candidates = problem.candidates();
  std::sort(candidates.begin(), candidates.end());
  const int n = static_cast<int>(candidates.size());
  const int m = problem.points();
  const std::uint64_t total = binomial(n, m);
  if (total > options_.max_subsets) {
    const std::string count = total == std::numeric_limits<std::uint64_t>::max() ? "more than 1.8e19"
                                                                                 : std::to_string(total);
    throw std::invalid_argument("exhaustive search over C(" + std::to_string(n) + ", " + std::to_string(m) + ") = " +
                                count + " subsets exceeds the limit of " + std::to_string(options_.max_subsets) +
                                "; choose fewer candidates (--candidates), a coarser model (--refine), or raise "
                                "--max-subsets");
  }

  const Stopwatch clock;
  const long long evaluations_at_start = problem.evaluations();
  const std::uint64_t chunks = (total + kChunk - 1) / kChunk;
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned thread_count = static_cast<unsigned>(
      std::min<std::uint64_t>(options_.threads > 0 ? options_.threads : hardware, std::max<std::uint64_t>(chunks, 1)));

  std::atomic<std::uint64_t> next_chunk{0};
  std::atomic<std::uint64_t> done{0};
  std::mutex mutex;  // guards everything below
  std::vector<Entry> staircase_entries;
  std::optional<Score> best_so_far;
  std::vector<TracePoint> trace;
  std::optional<Status> stopped;
  double last_progress = 0.0;

  auto work = [&] {
    std::vector<int> set(m);
    for (;;) {
      if (const auto stop = termination.budget_exhausted(problem.evaluations() - evaluations_at_start, clock.seconds())) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!stopped) stopped = stop;
        return;
      }
      const std::uint64_t chunk = next_chunk.fetch_add(1);
      if (chunk >= chunks) return;
      const std::uint64_t first = chunk * kChunk, last = std::min(total, first + kChunk);
      std::vector<int> positions = unrank(first, n, m);
      Staircase local;
      std::optional<Score> local_best;
      std::uint64_t rank = first;
      for (; rank < last; ++rank) {
        if ((rank - first) % 64 == 63) {
          if (const auto stop =
                  termination.budget_exhausted(problem.evaluations() - evaluations_at_start, clock.seconds())) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!stopped) stopped = stop;
            break;
          }
        }
        for (int i = 0; i < m; ++i) set[i] = candidates[positions[i]];
        const Score score = problem.score(problem.evaluate(set));
        if (!local_best || is_better(score, *local_best)) {
          local_best = score;
          std::lock_guard<std::mutex> lock(mutex);
          if (!best_so_far || is_better(score, *best_so_far)) {
            best_so_far = score;
            trace.push_back({clock.seconds(), problem.evaluations() - evaluations_at_start, score.force_closure,
                             score.value});
          }
        }
        local.feed({rank, score, set});
        next_subset(positions, n);
      }
      const std::uint64_t finished = done.fetch_add(rank - first) + (rank - first);
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& entry : local.entries()) staircase_entries.push_back(std::move(entry));
      const double now = clock.seconds();
      if (now - last_progress >= 0.2) {
        last_progress = now;
        const double fraction = static_cast<double>(finished) / static_cast<double>(total);
        const double left = fraction > 0 ? now * (1.0 - fraction) / fraction : 0.0;
        char line[160];
        std::snprintf(line, sizeof line, "exhaustive: %llu of %llu subsets (%.0f%%), about %.0f s left",
                      static_cast<unsigned long long>(finished), static_cast<unsigned long long>(total),
                      100.0 * fraction, left);
        report_progress(fraction, line);
      }
    }
  };

  std::vector<std::thread> threads;
  for (unsigned t = 1; t < thread_count; ++t) threads.emplace_back(work);
  work();
  for (auto& thread : threads) thread.join();

  // The merged staircase picks the same set whatever the chunks' order of completion.
  std::sort(staircase_entries.begin(), staircase_entries.end(),
            [](const Entry& a, const Entry& b) { return a.rank < b.rank; });
  Staircase merged;
  for (auto& entry : staircase_entries) merged.feed(std::move(entry));

  Result result;
  result.solver = name();
  result.seed = options_.seed;
  result.status = stopped.value_or(Status::proved_optimal);
  result.evaluations = problem.evaluations() - evaluations_at_start;
  result.visits = result.evaluations;
  if (const Entry* winner = merged.winner()) {
    result.elements = winner->set;
    result.quality = problem.report(result.elements);
  }
  std::sort(trace.begin(), trace.end(), [](const TracePoint& a, const TracePoint& b) { return a.seconds < b.seconds; });
  result.trace = std::move(trace);
  result.seconds = clock.seconds();
  return result;
}

}  // namespace holdfast
