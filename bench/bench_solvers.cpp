// Whole searches, each measured against its baseline in the same run: the pruned swap and the
// branch-and-bound enumeration against their plain forms, and the paper's sweep on the reference
// kernel (full hull, no pruning, one thread) against the fast kernel with pruning on two threads.
// Every benchmark also checks that both sides chose the same sets (counter same_sets = 1).
//
//   build/bench/holdfast_bench_solvers --benchmark_filter=Swap
#include <exhaustive/exhaustive.h>
#include <holdfast/problem.h>
#include <registry.h>

#include <benchmark/benchmark.h>

#include "bench_support.h"

#include <chrono>
#include <string>
#include <vector>

using namespace holdfast;
using holdfast::bench::model;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One side of a comparison: how Q1 is computed, whether bounds prune, how many threads.
struct Configuration {
  Kernel kernel;
  bool prune;
  int threads;
};
const Configuration kReference{Kernel::hull, false, 1};
const Configuration kFast{Kernel::fast, true, 2};

Result run_swap(const std::string& object, int points, double mu, const Configuration& configuration) {
  ContactSettings contact;
  contact.mu = mu;
  const Problem problem(model(object), contact, points, Measure::q1, {}, NonClosureRanking::signed_q1,
                        configuration.kernel);
  Termination limits;
  if (const long long cap = bench::paper_visit_cap(object)) limits.max_visits = cap;
  RunSettings run;
  run.threads = configuration.threads;
  return make_solver("swap", {{"prune", configuration.prune ? "true" : "false"}}, run)->solve(problem, limits);
}

// The paper's swap on reference object range(0) for m = range(1), mu 0.1, with its visit cap:
// the fast kernel pruned against the fast kernel plain, one thread each (the pruning alone), and
// the reference configuration for the whole gain.
void BM_Swap_PrunedAgainstPlain(benchmark::State& state) {
  const std::string& object = bench::reference_objects()[state.range(0)];
  const int points = static_cast<int>(state.range(1));
  double plain = 0, pruned = 0, reference = 0;
  bool same = true;
  long long evaluations_plain = 0, evaluations_pruned = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const Result a = run_swap(object, points, 0.1, {Kernel::fast, false, 1});
    plain = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const Result b = run_swap(object, points, 0.1, {Kernel::fast, true, 1});
    pruned = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const Result c = run_swap(object, points, 0.1, kReference);
    reference = seconds_since(start);
    same = a.elements == b.elements && a.elements == c.elements;
    evaluations_plain = a.evaluations;
    evaluations_pruned = b.evaluations;
  }
  state.counters["plain_s"] = plain;
  state.counters["pruned_s"] = pruned;
  state.counters["prune_ratio"] = plain / pruned;
  state.counters["reference_s"] = reference;
  state.counters["whole_ratio"] = reference / pruned;
  state.counters["evaluations_saved"] = 1.0 - static_cast<double>(evaluations_pruned) / evaluations_plain;
  state.counters["same_sets"] = same;
  state.SetLabel(object);
}
BENCHMARK(BM_Swap_PrunedAgainstPlain)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {4, 7, 11}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The README's main job (pawn, 7 points, mu 0.1, 300 visits per start): the reference
// configuration against the default one (fast kernel, pruning, all cores).
void BM_Swap_MainJob(benchmark::State& state) {
  double reference = 0, fast = 0;
  bool same = true;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const Result a = run_swap("pawn-1248.off", 7, 0.1, kReference);
    reference = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const Result b = run_swap("pawn-1248.off", 7, 0.1, kFast);
    fast = seconds_since(start);
    same = a.elements == b.elements;
  }
  state.counters["reference_s"] = reference;
  state.counters["fast_s"] = fast;
  state.counters["ratio"] = reference / fast;
  state.counters["same_sets"] = same;
}
BENCHMARK(BM_Swap_MainJob)->Unit(benchmark::kSecond)->Iterations(1);

// The certified optimum by enumeration, plain against branch and bound, both on two threads:
// dodecahedron-60 at m = 4, mu 0.2 (487,635 subsets), and 2D enumerations of millions of
// subsets. Counter subsets_per_s counts every subset, evaluated or ruled out.
void BM_Exhaustive_PrunedAgainstPlain(benchmark::State& state) {
  struct Case {
    const char* object;
    int points;
    double mu;
    int edges;
  };
  static const Case cases[] = {{"dodecahedron-60.off", 4, 0.2, 8},
                               {"rectangle-3x1-256.xy", 3, 0.1, 8},
                               {"ellipse-2x1-400.xy", 3, 0.2, 8}};
  const Case& c = cases[state.range(0)];
  ContactSettings contact;
  contact.mu = c.mu;
  contact.cone_edges = c.edges;
  const Problem problem(model(c.object), contact, c.points);
  ExhaustiveOptions plain, pruned;
  plain.prune = false;
  plain.max_subsets = pruned.max_subsets = 20'000'000;
  RunSettings two;
  two.threads = 2;
  double plain_s = 0, pruned_s = 0;
  bool same = true;
  double subsets = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const Result a = ExhaustiveSolver(plain, two).solve(problem, Termination{});
    plain_s = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const Result b = ExhaustiveSolver(pruned, two).solve(problem, Termination{});
    pruned_s = seconds_since(start);
    same = a.elements == b.elements;
    subsets = static_cast<double>(a.evaluations);
  }
  state.counters["plain_s"] = plain_s;
  state.counters["pruned_s"] = pruned_s;
  state.counters["ratio"] = plain_s / pruned_s;
  state.counters["subsets"] = subsets;
  state.counters["subsets_per_s"] = subsets / pruned_s;
  state.counters["same_sets"] = same;
  state.SetLabel(c.object);
}
BENCHMARK(BM_Exhaustive_PrunedAgainstPlain)->DenseRange(0, 2)->Unit(benchmark::kSecond)->Iterations(1);

// The paper's sweep with every element visited (five objects, six friction values, every m,
// three starts): the reference configuration on one core against the fast kernel with pruning on
// two threads. Range(0) = 1 runs the whole sweep on both sides (about 70 minutes for the
// reference); range(0) = 0 runs both sides on the lowest and highest friction only, m = 4, 7
// and 11 (2D: 3, 6, 11), which takes minutes.
void BM_PaperSweepAllElements(benchmark::State& state) {
  const bool whole = state.range(0) == 1;
  const std::vector<double> mus =
      whole ? std::vector<double>{0.01, 0.05, 0.10, 0.15, 0.20, 0.25} : std::vector<double>{0.01, 0.25};
  double reference_s = 0, fast_s = 0;
  bool same = true;
  int cases = 0;
  for (auto _ : state) {
    for (const std::string& object : bench::reference_objects()) {
      const bool planar = object.find(".xy") != std::string::npos;
      std::vector<int> ms;
      if (whole) {
        for (int m = planar ? 3 : 4; m <= 11; ++m) ms.push_back(m);
      } else {
        ms = planar ? std::vector<int>{3, 6, 11} : std::vector<int>{4, 7, 11};
      }
      for (double mu : mus) {
        for (int m : ms) {
          ContactSettings contact;
          contact.mu = mu;
          auto one_side = [&](const Configuration& configuration, double& seconds) {
            const Problem problem(model(object), contact, m, Measure::q1, {}, NonClosureRanking::signed_q1,
                                  configuration.kernel);
            RunSettings run;
            run.threads = configuration.threads;
            const auto start = std::chrono::steady_clock::now();
            const Result result =
                make_solver("swap", {{"prune", configuration.prune ? "true" : "false"}}, run)->solve(problem, Termination{});
            seconds += seconds_since(start);
            return result.elements;
          };
          same = one_side(kReference, reference_s) == one_side(kFast, fast_s) && same;
          ++cases;
        }
      }
    }
  }
  state.counters["cases"] = cases;
  state.counters["reference_s"] = reference_s;
  state.counters["fast_s"] = fast_s;
  state.counters["ratio"] = reference_s / fast_s;
  state.counters["same_sets"] = same;
}
BENCHMARK(BM_PaperSweepAllElements)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
