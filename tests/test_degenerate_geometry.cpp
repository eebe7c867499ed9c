// Degenerate geometry never fails: tiny and huge models, sliver triangles and near-duplicate
// vertices, coplanar or collinear contacts, one contact repeated, too few frictionless
// contacts. The result is "not force closure" or the right Q1, the same from both kernels, and
// nothing but a clear refusal ever escapes.
#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>
#include <registry.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace holdfast;
using nlohmann::json;

namespace {

void expect_kernels_agree(const Problem& fast, const Problem& hull, const std::vector<int>& set,
                          const std::string& what) {
  const Quality a = fast.evaluate(set), b = hull.evaluate(set);
  const double tolerance = 1e-9 * std::max(std::abs(a.signed_q1), std::abs(b.signed_q1)) + 1e-12;
  EXPECT_NEAR(a.signed_q1, b.signed_q1, tolerance) << what;
  EXPECT_EQ(a.force_closure, b.force_closure) << what;
  EXPECT_TRUE(std::isfinite(a.q1) && std::isfinite(a.signed_q1)) << what;
}

// A cube whose edge from corner 0 to corner 1 is split at `at` (a fraction of its length) near
// corner 0: the two faces along it get a near-duplicate vertex and two sliver triangles.
Model cube_with_sliver(double at) {
  const Model cube = load_model(test::dataset("cube.off"));
  std::vector<Eigen::Vector3d> vertices = cube.vertices();
  std::vector<std::array<int, 3>> triangles = cube.triangles();
  // The first edge of the first triangle, shared with exactly one other triangle.
  const int a = triangles[0][0], b = triangles[0][1];
  const int split = static_cast<int>(vertices.size());
  vertices.push_back(vertices[a] + at * (vertices[b] - vertices[a]));
  std::vector<std::array<int, 3>> refined;
  for (const auto& t : triangles) {
    int edge = -1;
    for (int i = 0; i < 3; ++i) {
      if ((t[i] == a && t[(i + 1) % 3] == b) || (t[i] == b && t[(i + 1) % 3] == a)) edge = i;
    }
    if (edge < 0) {
      refined.push_back(t);
      continue;
    }
    const int u = t[edge], v = t[(edge + 1) % 3], w = t[(edge + 2) % 3];
    refined.push_back({u, split, w});  // the same winding on both halves
    refined.push_back({split, v, w});
  }
  return Model::mesh(vertices, refined, "cube with a sliver");
}

}  // namespace

// Scale changes nothing with lambda auto: the same optimum on a cube of size 1e-6 and 1e6, and
// the same swap result on the pawn, from both kernels.
TEST(DegenerateGeometry, TinyAndHugeModelsGiveTheSameResults) {
  for (const std::string name : {"cube.off", "pawn-312.off"}) {
    const auto original = test::shared_dataset(name);
    const bool cube = name == "cube.off";
    std::vector<int> expected;
    double expected_q1 = 0;
    for (double scale : {1.0, 1e-6, 1e6}) {
      const auto model = std::make_shared<const Model>(
          test::transformed(*original, Eigen::Matrix3d::Identity(), Eigen::Vector3d(3, -2, 1) * scale, scale));
      for (Kernel kernel : {Kernel::fast, Kernel::hull}) {
        const Problem problem(model, test::contact_settings(0.3, 4), cube ? 4 : 5, Measure::q1, {},
                              NonClosureRanking::signed_q1, kernel);
        Termination limits;
        if (!cube) limits.max_visits = 40;
        const Result result =
            make_solver(cube ? "exhaustive" : "swap", {})->solve(problem, limits);
        const std::string what = name + " scaled " + std::to_string(scale) + " " + to_string(kernel);
        if (expected.empty()) {
          expected = result.elements;
          expected_q1 = result.quality.q1;
          ASSERT_GT(expected_q1, 0.0) << what;
        }
        EXPECT_EQ(result.elements, expected) << what;
        EXPECT_NEAR(result.quality.q1, expected_q1, 1e-9 * expected_q1) << what;
      }
    }
  }
}

// Sliver triangles next to a near-duplicate vertex (1e-9 of an edge from a corner): the model is
// accepted, every set evaluates alike in both kernels, and searches run.
TEST(DegenerateGeometry, SliverTrianglesAndNearDuplicateVertices) {
  for (double at : {1e-3, 1e-6, 1e-9}) {
    const auto model = std::make_shared<const Model>(cube_with_sliver(at));
    ASSERT_EQ(model->element_count(), 14);
    const Problem fast(model, test::contact_settings(0.2, 4), 4);
    const Problem hull(model, test::contact_settings(0.2, 4), 4, Measure::q1, {}, NonClosureRanking::signed_q1,
                       Kernel::hull);
    Rng rng(17);
    for (int trial = 0; trial < 200; ++trial) {
      const int m = 2 + static_cast<int>(rng.below(6));
      expect_kernels_agree(fast, hull, test::random_subset(rng, model->element_count(), m),
                           "sliver at " + std::to_string(at));
    }
    // The slivers themselves in a set, with their big neighbours.
    expect_kernels_agree(fast, hull, {0, 1, 12, 13}, "the sliver triangles");
    const Result a = ExhaustiveSolver().solve(fast, Termination{});
    const Result b = ExhaustiveSolver().solve(hull, Termination{});
    EXPECT_EQ(a.elements, b.elements);
    EXPECT_TRUE(a.quality.force_closure);
  }
}

// Contacts that cannot be force closure, given through the command line: coplanar (all on one
// face of the cube), collinear (one side of the rectangle), one contact repeated, too few
// frictionless contacts. Exit 0, "not force closure", the same signed Q1 from both kernels.
TEST(DegenerateGeometry, ContactsThatCannotHoldAreNotForceClosure) {
  const std::string dir = test::temp_dir();
  struct Case {
    std::string model, contacts, mu;
  };
  const std::vector<Case> cases = {
      {"cube.off", "x,y,z,nx,ny,nz\n0.2,0.3,1,0,0,-1\n-0.5,0.1,1,0,0,-1\n0.4,-0.6,1,0,0,-1\n0,0,1,0,0,-1\n", "0.3"},
      {"rectangle-3x1.xy", "-1,-0.5,0,1\n0,-0.5,0,1\n1,-0.5,0,1\n1.4,-0.5,0,1\n", "0.2"},
      {"cube.off", "0.2,0.3,1,0,0,-1\n0.2,0.3,1,0,0,-1\n0.2,0.3,1,0,0,-1\n0.2,0.3,1,0,0,-1\n", "0.5"},
      {"cube.off", "1,0,0,-1,0,0\n-1,0,0,1,0,0\n0,1,0,0,-1,0\n0,-1,0,0,1,0\n0,0,1,0,0,-1\n0,0,-1,0,0,1\n", "0"},
  };
  int index = 0;
  for (const Case& c : cases) {
    const std::string file = dir + "/contacts-" + std::to_string(index++) + ".csv";
    test::write_text(file, c.contacts);
    std::vector<json> results;
    for (const char* kernel : {"fast", "hull"}) {
      const test::CliRun run = test::run_cli(
          {"evaluate", test::dataset(c.model), "--contacts", file, "--mu", c.mu, "--kernel", kernel, "--json"});
      ASSERT_EQ(run.status, 0) << c.model << " " << c.contacts << "\n" << run.err;
      results.push_back(json::parse(run.out));
      EXPECT_EQ(results.back().at("force_closure"), false) << c.contacts;
      EXPECT_EQ(results.back().at("q1"), 0.0) << c.contacts;
    }
    EXPECT_NEAR(results[0].at("signed_q1").get<double>(), results[1].at("signed_q1").get<double>(), 1e-12)
        << c.contacts;
  }
}
