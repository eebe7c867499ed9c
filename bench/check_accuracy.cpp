// How closely the LP check agrees with the kernel: random contact sets on the reference objects
// (2D and 3D, 3 to 12 points, mu from 0 to 0.5, 4 to 8 cone edges), each checked with the
// command line's options. One line per model, then the worst figures over every set:
//   build/bench/holdfast_check_accuracy [SETS_PER_MODEL [SEED]]      (default 40 sets, seed 1)
// Exits 1 when any set disagrees, so that it doubles as a long-running test.
#include <check/lp_check.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

struct Figures {
  int closure_sets = 0, other_sets = 0, disagreements = 0;
  double relative = 0.0;           // max |LP estimate - kernel Q1| / kernel Q1, force-closure sets
  double critical_relative = 0.0;  // max |r(u*) - kernel Q1| / kernel Q1
  double primal_relative = 0.0;    // the same with Ipopt's primal distances
  double smallest_q1 = 1e300;      // of the force-closure sets, relative to the wrench scale
  double gap = 0.0;                // largest primal-dual gap of a ray, relative to the wrench scale
  int most_wrenches = 0;
  double seconds = 0.0;
  long long solves = 0, iterations = 0;

  int sets() const { return closure_sets + other_sets; }
  void merge(const Figures& other) {
    closure_sets += other.closure_sets;
    other_sets += other.other_sets;
    disagreements += other.disagreements;
    relative = std::max(relative, other.relative);
    critical_relative = std::max(critical_relative, other.critical_relative);
    primal_relative = std::max(primal_relative, other.primal_relative);
    smallest_q1 = std::min(smallest_q1, other.smallest_q1);
    gap = std::max(gap, other.gap);
    most_wrenches = std::max(most_wrenches, other.most_wrenches);
    seconds += other.seconds;
    solves += other.solves;
    iterations += other.iterations;
  }
  void add(const check::CheckResult& result) {
    const double q1 = result.claim.q1;
    if (result.claim.force_closure) {
      ++closure_sets;
      relative = std::max(relative, std::abs(result.disagreement) / q1);
      critical_relative = std::max(critical_relative, std::abs(result.critical_distance - q1) / q1);
      double primal = 1e300;
      for (const auto& ray : result.rays) primal = std::min(primal, ray.primal_distance);
      primal_relative = std::max(primal_relative, std::abs(primal - q1) / q1);
      smallest_q1 = std::min(smallest_q1, q1 / result.scale);
    } else {
      ++other_sets;
    }
    gap = std::max(gap, result.largest_gap);
    most_wrenches = std::max(most_wrenches, result.wrench_count);
    seconds += result.seconds;
    solves += result.lp_count;
    iterations += result.ipopt_iterations;
    disagreements += result.agrees ? 0 : 1;
  }
};

void print_header() {
  fmt::print("{:<22} {:>7} {:>5} {:>10} {:>10} {:>10} {:>10} {:>9} {:>5} {:>8} {:>7}  {}\n", "model", "closure", "not",
             "LP rel", "r(u*) rel", "primal rel", "min Q1", "gap", "n<=", "ms/set", "it/set", "verdict");
}

void print(const std::string& name, const Figures& f) {
  const int sets = std::max(1, f.sets());
  fmt::print("{:<22} {:>7} {:>5} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e} {:>9.2e} {:>5} {:>8.1f} {:>7.0f}  {}\n", name,
             f.closure_sets, f.other_sets, f.relative, f.critical_relative, f.primal_relative,
             f.closure_sets ? f.smallest_q1 : 0.0, f.gap, f.most_wrenches, 1e3 * f.seconds / sets,
             static_cast<double>(f.iterations) / sets,
             f.disagreements ? fmt::format("{} DISAGREE", f.disagreements) : "all agree");
}

}  // namespace

int main(int argc, char** argv) {
  const int sets = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (sets < 1) {
    fmt::print(stderr, "usage: holdfast_check_accuracy [SETS_PER_MODEL >= 1 [SEED]]\n");
    return 2;
  }
  struct Case {
    const char* model;
    int refine;
  };
  const std::vector<Case> cases = {{"square.xy", 2},          {"lshape.xy", 2},          {"ellipse-2x1-400.xy", 0},
                                   {"rectangle-3x1-256.xy", 0}, {"cube.off", 1},           {"octahedron.off", 2},
                                   {"tetrahedron-256.off", 0}, {"dodecahedron-60.off", 0}, {"pawn-312.off", 0}};
  fmt::print("{} random sets per model, seed {}; relative figures over force-closure sets, 'min Q1' and 'gap' "
             "relative to the largest wrench, n = wrenches\n",
             sets, seed);
  print_header();
  Figures total;
  Rng rng(seed);
  for (const auto& c : cases) {
    const auto model = std::make_shared<const Model>(
        refine(load_model(std::string(HOLDFAST_DATASETS_DIR) + "/" + c.model), c.refine));
    Figures figures;
    for (int i = 0; i < sets; ++i) {
      ContactSettings contact;
      contact.mu = std::vector<double>{0.0, 0.1, 0.25, 0.5}[rng.below(4)];
      contact.cone_edges = 4 + static_cast<int>(rng.below(5));
      const int fewest = model->dimension() == 2 ? 3 : 4;
      const int points = std::min(model->element_count(), fewest + static_cast<int>(rng.below(9)));
      const Problem problem(model, contact, points);
      std::vector<int> set(model->element_count());
      std::iota(set.begin(), set.end(), 0);
      rng.shuffle(set);
      set.resize(points);
      std::sort(set.begin(), set.end());
      Eigen::MatrixXd wrenches;
      problem.wrenches().gather(set, wrenches);
      const check::CheckResult result = check::check_q1(wrenches, check::kernel_claim(wrenches));
      figures.add(result);
      if (!result.agrees) {
        std::string ids;
        for (int id : set) ids += (ids.empty() ? "" : ",") + std::to_string(id);
        fmt::print("  DISAGREE {} --refine {} --elements {} --mu {} --cone-edges {}: {}\n", c.model, c.refine, ids,
                   contact.mu, contact.cone_edges, result.verdict);
      }
    }
    print(c.model, figures);
    total.merge(figures);
  }
  print("all", total);
  return total.disagreements ? 1 : 0;
}
