// Scale on a scanned mesh: the rocker arm (../shared/meshes, 20,088 triangles) refined range(0)
// times (80,352, 321,408, 1,285,632 triangles).
//   - the farthest-point sequence (max tree) against the scan it replaced
//     (tests/reference_farthest_point.h), both whole, side by side in one run, and checked equal;
//   - a whole swap search (7 points, mu 0.2, every element visited, the three default starts,
//     2 threads): its time against the element count and the evaluations.
//
//   build/bench/holdfast_bench_scale --benchmark_filter=FarthestPoint
//   build/bench/holdfast_bench_scale --benchmark_filter=Search
#include <holdfast/element_graph.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/sampling.h>
#include <registry.h>

#include <benchmark/benchmark.h>

#include "reference_farthest_point.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The rocker arm refined `levels` times, loaded once per level; null without the shared meshes.
std::shared_ptr<const Model> rocker_arm(int levels) {
  static std::map<int, std::shared_ptr<const Model>> cache;
  auto& slot = cache[levels];
  const std::string path = std::string(HOLDFAST_SHARED_MESHES_DIR) + "/rocker-arm.obj";
  if (!slot && std::filesystem::exists(path)) slot = std::make_shared<const Model>(refine(load_model(path), levels));
  return slot;
}

// The whole sequence from element 0 under the search's default graph (extended neighbours,
// euclidean steps): the tree, then the scan (skipped from 3 levels: about 20 minutes, as its
// O(n^2) predicts from the levels below), same_order = 1 when both gave the same sequence.
void BM_FarthestPoint_TreeAgainstScan(benchmark::State& state) {
  const int levels = static_cast<int>(state.range(0));
  const auto arm = rocker_arm(levels);
  if (!arm) return state.SkipWithError("no shared meshes");
  const ElementGraph graph(*arm, Neighborhood::extended, DistanceKind::euclidean);
  std::vector<int> all(arm->element_count());
  std::iota(all.begin(), all.end(), 0);
  const bool with_scan = levels < 3;
  double tree = 0, scan = 0;
  bool same = true;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const auto order = farthest_point_order(graph, all, 0);
    tree = seconds_since(start);
    if (with_scan) {
      start = std::chrono::steady_clock::now();
      const auto reference = reference::farthest_point_scan_order(graph, all, 0, arm->element_count());
      scan = seconds_since(start);
      same = order == reference;
    }
  }
  state.counters["triangles"] = arm->element_count();
  state.counters["tree_s"] = tree;
  if (with_scan) {
    state.counters["scan_s"] = scan;
    state.counters["ratio"] = scan / tree;
    state.counters["same_order"] = same;
  }
}
BENCHMARK(BM_FarthestPoint_TreeAgainstScan)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kSecond);

// The case: 7 points, mu 0.2, every element visited, three starts, on 2 threads.
// seconds_per_kevaluation should stay about flat as the mesh grows.
void BM_Search_AgainstElementCount(benchmark::State& state) {
  const int levels = static_cast<int>(state.range(0));
  const auto arm = rocker_arm(levels);
  if (!arm) return state.SkipWithError("no shared meshes");
  ContactSettings contact;
  contact.mu = 0.2;
  double seconds = 0;
  Result result;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Problem problem(arm, contact, 7);
    RunSettings run;
    run.threads = 2;
    result = make_solver("swap", {}, run)->solve(problem, Termination{});
    seconds = seconds_since(start);
  }
  state.counters["triangles"] = arm->element_count();
  state.counters["seconds"] = seconds;
  state.counters["evaluations"] = static_cast<double>(result.evaluations);
  state.counters["seconds_per_kevaluation"] = 1000.0 * seconds / static_cast<double>(result.evaluations);
  state.counters["exhausted"] = result.status == Status::exhausted;
  state.counters["q1"] = result.quality.q1;
}
BENCHMARK(BM_Search_AgainstElementCount)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
