// The result does not change when the model is moved, scaled (with lambda auto), rotated (2D,
// and 3D without friction: SPEC section 2), re-oriented, or stored in another file format.
#include "test_support.h"

#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace holdfast;

namespace {

struct Case {
  std::string name;
  double mu;
  int points;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"lshape.xy", 0.3, 4},          {"triangle.xy", 0.2, 3},       {"ellipse-2x1-400.xy", 0.1, 4},
      {"rectangle-3x1.xy", 0.0, 4},   {"pawn-312.off", 0.1, 6},      {"dodecahedron-60.off", 0.0, 7},
      {"tetrahedron-256.off", 0.25, 5}, {"cube.off", 0.0, 8},
  };
  return all;
}

std::vector<std::vector<int>> sets_for(const Model& model, int m, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<int>> sets;
  for (int k = 0; k < 8; ++k) {
    std::vector<int> all(model.element_count());
    for (int i = 0; i < model.element_count(); ++i) all[i] = i;
    rng.shuffle(all);
    all.resize(m);
    sets.push_back(all);
  }
  return sets;
}


void expect_same(const Quality& a, const Quality& b, const std::string& what) {
  EXPECT_EQ(a.force_closure, b.force_closure) << what;
  EXPECT_NEAR(a.q1, b.q1, 1e-9 * std::abs(a.q1) + 1e-12) << what;
  EXPECT_NEAR(a.q2, b.q2, 1e-9 * std::abs(a.q2) + 1e-12) << what;
  EXPECT_NEAR(a.q3, b.q3, 1e-9 * std::abs(a.q3) + 1e-12) << what;
  EXPECT_NEAR(a.signed_q1, b.signed_q1, 1e-9 * std::abs(a.signed_q1) + 1e-12) << what;
}

// Compares every set's quality on `original` and `changed` (ids mapped by `map`).
template <typename Map>
int compare(const Model& original, const Model& changed, double mu, int m, Map map, const std::string& what) {
  const Problem a(std::make_shared<const Model>(original), test::contact_settings(mu), m);
  const Problem b(std::make_shared<const Model>(changed), test::contact_settings(mu), m);
  int closures = 0;
  for (const auto& set : sets_for(original, m, 99)) {
    std::vector<int> mapped;
    for (int e : set) mapped.push_back(map(e));
    const Quality qa = a.report(set);
    expect_same(qa, b.report(mapped), what);
    closures += qa.force_closure;
  }
  return closures;
}

int identity(int e) { return e; }

}  // namespace

TEST(Invariance, Translation) {
  int closures = 0;
  for (const auto& c : cases()) {
    const Model model = load_model(test::dataset(c.name));
    const Model moved = test::transformed(model, Eigen::Matrix3d::Identity(), Eigen::Vector3d(3.7, -12.5, 100.0));
    closures += compare(model, moved, c.mu, c.points, identity, c.name + " moved");
  }
  EXPECT_GT(closures, 5);  // the invariance was checked on force-closure sets too
}

TEST(Invariance, UniformScalingWithLambdaAuto) {
  for (const auto& c : cases()) {
    const Model model = load_model(test::dataset(c.name));
    for (double scale : {0.01, 2.5, 1000.0}) {
      const Model scaled = test::transformed(model, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), scale);
      compare(model, scaled, c.mu, c.points, identity, c.name + " scaled");
    }
  }
}

TEST(Invariance, RotationInTwoDimensions) {
  for (const auto& c : cases()) {
    const Model model = load_model(test::dataset(c.name));
    if (model.dimension() != 2) continue;
    for (double angle : {0.3, 2.0, -1.234}) {
      const Model turned = test::transformed(model, test::rotation(angle, Eigen::Vector3d::UnitZ()),
                                                Eigen::Vector3d(1, 2, 0));
      compare(model, turned, c.mu, c.points, identity, c.name + " rotated");
    }
  }
}

TEST(Invariance, RotationInThreeDimensionsWithoutFriction) {
  for (const auto& c : cases()) {
    const Model model = load_model(test::dataset(c.name));
    if (model.dimension() != 3) continue;
    const Model turned = test::transformed(model, test::rotation(0.7, Eigen::Vector3d(1, -2, 0.5)),
                                              Eigen::Vector3d(0.5, 0, -3));
    compare(model, turned, 0.0, std::max(c.points, 7), identity, c.name + " rotated, mu 0");
  }
}

// SPEC section 2: with friction, rotating a 3D model turns each k-edge cone about its normal,
// so Q1 moves. That the kernel reproduces this shows the cone basis is tied to the world axes.
TEST(Invariance, RotationWithFrictionMovesTheConeApproximation) {
  const Model model = refine(load_model(test::dataset("octahedron.off")), 1);
  const Model turned = test::transformed(model, test::rotation(0.4, Eigen::Vector3d(1, 1, 0)),
                                            Eigen::Vector3d::Zero());
  const std::vector<int> set = {0, 5, 10, 15, 20, 25, 30};
  const Problem a(std::make_shared<const Model>(model), test::contact_settings(0.5), 7);
  const Problem b(std::make_shared<const Model>(turned), test::contact_settings(0.5), 7);
  const Quality qa = a.report(set), qb = b.report(set);
  ASSERT_TRUE(qa.force_closure);
  EXPECT_GT(std::abs(qa.q1 - qb.q1), 1e-6 * qa.q1);
}

TEST(Invariance, OrientationFlip) {
  for (const auto& c : cases()) {
    const Model model = load_model(test::dataset(c.name));
    const Model flipped = test::reversed(model);
    ASSERT_NE(model.reversed(), flipped.reversed());
    compare(model, flipped, c.mu, c.points, [&](int e) { return test::reversed_id(model, e); },
            c.name + " flipped");
  }
}

TEST(Invariance, FileFormatsGiveIdenticalResults) {
  const std::string dir = test::temp_dir();
  for (const std::string name : {"pawn-312.off", "dodecahedron-60.off"}) {
    const Model model = load_model(test::dataset(name));
    const Problem reference(std::make_shared<const Model>(model), test::contact_settings(0.2), 6);
    for (const std::string format : {"obj", "ply", "stl", "off"}) {
      const std::string path = dir + "/model." + format;
      save_model(model, path);
      const Problem other(std::make_shared<const Model>(load_model(path)), test::contact_settings(0.2), 6);
      for (const auto& set : sets_for(model, 6, 5)) {
        const Quality a = reference.report(set), b = other.report(set);
        // STL numbers vertices in facet order, so sums over vertices round differently: the
        // last bits may move, nothing more.
        expect_same(a, b, name + " as " + format);
        EXPECT_NEAR(a.q1, b.q1, 1e-13 * std::abs(a.q1));
      }
    }
  }
}
