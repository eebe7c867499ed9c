// Costs of the kernel's hot paths and of the reference solver. Each family has a baseline
// measured in the same run, so that a change reads as a ratio, not as machine-dependent times.
#include <holdfast/element_graph.h>
#include <holdfast/min_norm_point.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>
#include <holdfast/sampling.h>
#include <swap/swap.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <numeric>
#include <string>

using namespace holdfast;

namespace {

std::shared_ptr<const Model> model(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const Model>> cache;
  auto& slot = cache[name];
  if (!slot) slot = std::make_shared<const Model>(load_model(std::string(HOLDFAST_DATASETS_DIR) + "/" + name));
  return slot;
}

std::vector<std::vector<int>> random_sets(const Model& m, int points, int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<int>> sets;
  for (int i = 0; i < count; ++i) {
    std::vector<int> all(m.element_count());
    std::iota(all.begin(), all.end(), 0);
    rng.shuffle(all);
    all.resize(points);
    sets.push_back(all);
  }
  return sets;
}

// Random 7-point sets on the pawn (mostly not force closure) and, separately, force-closure
// ones: the ball-only path skips qhull for the former.
void run_quality(benchmark::State& state, QualityParts parts, bool closure_only) {
  ContactSettings contact;
  contact.cone_edges = static_cast<int>(state.range(0));
  const Problem problem(model("pawn-312.off"), contact, 7);
  std::vector<std::vector<int>> sets;
  for (const auto& set : random_sets(problem.model(), 7, 400, 1)) {
    if (!closure_only || problem.report(set).force_closure) sets.push_back(set);
    if (sets.size() == 40) break;
  }
  Eigen::MatrixXd wrenches;
  std::size_t i = 0;
  for (auto _ : state) {
    problem.wrenches().gather(sets[i++ % sets.size()], wrenches);
    benchmark::DoNotOptimize(compute_quality(wrenches, parts));
  }
  state.counters["sets"] = static_cast<double>(sets.size());
}

void BM_Quality_FullHull_RandomSets(benchmark::State& state) { run_quality(state, QualityParts::all, false); }
void BM_Quality_BallOnly_RandomSets(benchmark::State& state) { run_quality(state, QualityParts::ball_only, false); }
void BM_Quality_FullHull_ClosureSets(benchmark::State& state) { run_quality(state, QualityParts::all, true); }
void BM_Quality_BallOnly_ClosureSets(benchmark::State& state) { run_quality(state, QualityParts::ball_only, true); }
BENCHMARK(BM_Quality_FullHull_RandomSets)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Quality_BallOnly_RandomSets)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Quality_FullHull_ClosureSets)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Quality_BallOnly_ClosureSets)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// Wolfe's nearest point alone: what a set that is not force closure costs in a Q1 search.
void BM_NearestPoint_RandomSets(benchmark::State& state) {
  ContactSettings contact;
  contact.cone_edges = static_cast<int>(state.range(0));
  const Problem problem(model("pawn-312.off"), contact, 7);
  const auto sets = random_sets(problem.model(), 7, 40, 1);
  Eigen::MatrixXd wrenches;
  std::size_t i = 0;
  for (auto _ : state) {
    problem.wrenches().gather(sets[i++ % sets.size()], wrenches);
    benchmark::DoNotOptimize(min_norm_point(wrenches));
  }
}
BENCHMARK(BM_NearestPoint_RandomSets)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_Quality_Planar(benchmark::State& state) {
  ContactSettings contact;
  const Problem problem(model("ellipse-2x1-400.xy"), contact, static_cast<int>(state.range(0)));
  const auto sets = random_sets(problem.model(), problem.points(), 64, 2);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(problem.report(sets[i++ % sets.size()]));
}
BENCHMARK(BM_Quality_Planar)->Arg(3)->Arg(6)->Arg(11)->Unit(benchmark::kMicrosecond);

// The whole farthest-point sequence over the refined pawn, from its first element.
void BM_FarthestPointSequence(benchmark::State& state) {
  const Model& pawn = *model("pawn-1248.off");
  const ElementGraph graph(pawn, Neighborhood::extended, DistanceKind::euclidean);
  std::vector<int> all(pawn.element_count());
  std::iota(all.begin(), all.end(), 0);
  for (auto _ : state) benchmark::DoNotOptimize(farthest_point_order(graph, all, 0));
}
BENCHMARK(BM_FarthestPointSequence)->Unit(benchmark::kMillisecond);

// Building a model: validation, normals, centroid and both adjacencies, for the cube refined to
// 12 * 4^K triangles. The time per triangle should stay flat from K = 4 to K = 8 (the build
// sorts; it must scale linearly up to the logarithm).
void BM_RefineAndBuildMesh(benchmark::State& state) {
  const auto cube = model("cube.off");
  const int levels = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(refine(*cube, levels).element_count());
  state.counters["triangles"] = 12.0 * std::pow(4.0, levels);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 12 * std::pow(4.0, levels)));
}
BENCHMARK(BM_RefineAndBuildMesh)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

// The reference solver as the paper ran it on the pawn: 7 points, mu 0.1, 300 visits per start.
void BM_SwapPawn(benchmark::State& state) {
  ContactSettings contact;
  const Problem problem(model("pawn-1248.off"), contact, 7);
  Termination termination;
  termination.max_visits = state.range(0);
  double q1 = 0;
  for (auto _ : state) q1 = SwapSolver().solve(problem, termination).quality.q1;
  state.counters["q1"] = q1;
}
BENCHMARK(BM_SwapPawn)->Arg(100)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
