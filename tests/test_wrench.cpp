#include "test_support.h"

#include <holdfast/contact.h>
#include <holdfast/model_io.h>
#include <holdfast/wrench.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace holdfast;

namespace {

ContactSettings friction(double mu, int edges = 8, ConeNorm norm = ConeNorm::unit_normal) {
  ContactSettings settings;
  settings.mu = mu;
  settings.cone_edges = edges;
  settings.cone_norm = norm;
  return settings;
}

}  // namespace

TEST(Wrench, TwoDimensionalConeEdgesFollowTheSpec) {
  // n = (0, 1): t = (-n_y, n_x) = (-1, 0); edges n + mu t and n - mu t.
  const Eigen::Matrix3Xd edges = cone_edges(Eigen::Vector3d(0, 1, 0), 2, friction(0.3));
  ASSERT_EQ(edges.cols(), 2);
  EXPECT_TRUE(edges.col(0).isApprox(Eigen::Vector3d(-0.3, 1, 0)));
  EXPECT_TRUE(edges.col(1).isApprox(Eigen::Vector3d(0.3, 1, 0)));
}

TEST(Wrench, FrictionlessContactHasOneEdge) {
  const Eigen::Matrix3Xd edges = cone_edges(Eigen::Vector3d(0, 0, 1), 3, friction(0.0));
  ASSERT_EQ(edges.cols(), 1);
  EXPECT_EQ(edges.col(0), Eigen::Vector3d(0, 0, 1));
}

TEST(Wrench, ThreeDimensionalBasisUsesTheXAxisBelowThreshold) {
  // n = z: |n_x| < 0.9, so t1 = x and t2 = n x t1 = y; edge j at angle 2 pi j / k.
  const double mu = 0.5;
  const Eigen::Matrix3Xd edges = cone_edges(Eigen::Vector3d(0, 0, 1), 3, friction(mu, 4));
  ASSERT_EQ(edges.cols(), 4);
  EXPECT_TRUE(edges.col(0).isApprox(Eigen::Vector3d(mu, 0, 1)));
  EXPECT_TRUE(edges.col(1).isApprox(Eigen::Vector3d(0, mu, 1)));
  EXPECT_TRUE(edges.col(2).isApprox(Eigen::Vector3d(-mu, 0, 1)));
  EXPECT_TRUE(edges.col(3).isApprox(Eigen::Vector3d(0, -mu, 1)));
}

TEST(Wrench, ThreeDimensionalBasisSwitchesToTheYAxisAtThreshold) {
  // |n_x| = 0.9 is not below 0.9: t1 comes from the y axis.
  const Eigen::Vector3d n(0.9, 0.0, std::sqrt(1.0 - 0.81));
  const Eigen::Matrix3Xd edges = cone_edges(n, 3, friction(1.0, 4));
  const Eigen::Vector3d t1 = edges.col(0) - n;  // mu = 1, angle 0
  EXPECT_NEAR(t1.x(), 0.0, 1e-15);
  EXPECT_NEAR(t1.y(), 1.0, 1e-15);
  EXPECT_NEAR(t1.z(), 0.0, 1e-15);
  // Just below the threshold the x axis is used: t1 has a non-zero x component.
  const Eigen::Vector3d m = Eigen::Vector3d(0.8999, 0.0, 1.0).normalized();
  const Eigen::Vector3d s1 = cone_edges(m, 3, friction(1.0, 4)).col(0) - m;
  EXPECT_GT(std::abs(s1.x()), 0.1);
}

TEST(Wrench, EdgesLieOnTheFrictionConeWithBothNormalisations) {
  const double mu = 0.25;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Matrix3Xd normal_one = cone_edges(n, 3, friction(mu, 8, ConeNorm::unit_normal));
  const Eigen::Matrix3Xd unit = cone_edges(n, 3, friction(mu, 8, ConeNorm::unit_edge));
  ASSERT_EQ(normal_one.cols(), 8);
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(normal_one.col(j).dot(n), 1.0, 1e-15);
    EXPECT_NEAR(normal_one.col(j).norm(), std::sqrt(1 + mu * mu), 1e-15);
    EXPECT_NEAR(unit.col(j).norm(), 1.0, 1e-15);
    EXPECT_TRUE(unit.col(j).isApprox(normal_one.col(j) / std::sqrt(1 + mu * mu)));
  }
  // Consecutive edges are 2 pi / k apart around the normal.
  const Eigen::Vector3d a = normal_one.col(0) - n, b = normal_one.col(1) - n;
  EXPECT_NEAR(std::acos(a.dot(b) / (a.norm() * b.norm())), 2 * M_PI / 8, 1e-12);
}

TEST(Wrench, TorqueIsLambdaTimesMomentAboutTheOrigin) {
  TorqueFrame frame;
  frame.origin = Eigen::Vector3d(1, 2, 3);
  frame.lambda = 0.5;
  const Eigen::Vector3d force(0, 0, 1), point(2, 2, 3);
  const Eigen::VectorXd w = wrench(force, point, 3, frame);
  ASSERT_EQ(w.size(), 6);
  // (p - o) x f = (1, 0, 0) x (0, 0, 1) = (0, -1, 0).
  EXPECT_TRUE(w.isApprox((Eigen::VectorXd(6) << 0, 0, 1, 0, -0.5, 0).finished()));
  TorqueFrame flat;
  flat.origin = Eigen::Vector3d(0, 0, 0);
  flat.lambda = 2.0;
  const Eigen::VectorXd w2 = wrench(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(3, 0, 0), 2, flat);
  ASSERT_EQ(w2.size(), 3);
  EXPECT_TRUE(w2.isApprox(Eigen::Vector3d(0, 1, 6)));  // 3 * 1 - 0 * 0, times 2
}

TEST(Wrench, TorqueFrameAutoLambdaIsOneOverRho) {
  const Model square = load_model(test::dataset("square.xy"));
  const TorqueFrame frame = torque_frame(square, ContactSettings{});
  EXPECT_TRUE(frame.origin.isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_DOUBLE_EQ(frame.rho, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(frame.lambda, 1.0 / std::sqrt(0.5));
  ContactSettings explicit_settings;
  explicit_settings.lambda = 3.0;
  explicit_settings.torque_origin = Eigen::Vector3d(0, 0, 0);
  const TorqueFrame other = torque_frame(square, explicit_settings);
  EXPECT_DOUBLE_EQ(other.lambda, 3.0);
  EXPECT_DOUBLE_EQ(other.rho, std::sqrt(2.0));  // from (0, 0) to the corner (1, 1)
  EXPECT_FALSE(other.lambda_auto);
  EXPECT_FALSE(other.origin_at_centroid);
}

TEST(Wrench, TableHoldsEveryContactsEdgesInOrder) {
  const Model cube = load_model(test::dataset("cube.off"));
  const ContactSettings settings = friction(0.2, 5);
  const TorqueFrame frame = torque_frame(cube, settings);
  const auto contacts = element_contacts(cube);
  const WrenchTable table(contacts, 3, settings, frame);
  EXPECT_EQ(table.wrench_dimension(), 6);
  EXPECT_EQ(table.edges_per_contact(), 5);
  EXPECT_EQ(table.wrenches().cols(), 12 * 5);
  for (int c = 0; c < 12; ++c) {
    const Eigen::Matrix3Xd edges = cone_edges(contacts[c].normal, 3, settings);
    for (int j = 0; j < 5; ++j) {
      EXPECT_TRUE(table.wrenches().col(c * 5 + j).isApprox(wrench(edges.col(j), contacts[c].point, 3, frame)));
    }
    const Eigen::VectorXd normal = wrench(contacts[c].normal, contacts[c].point, 3, frame);
    EXPECT_TRUE(table.normal_wrench_directions().col(c).isApprox(normal.normalized()));
  }
  Eigen::MatrixXd gathered;
  table.gather({7, 2}, gathered);
  ASSERT_EQ(gathered.cols(), 10);
  EXPECT_EQ(gathered.leftCols(5), table.wrenches().middleCols(35, 5));
  EXPECT_EQ(gathered.rightCols(5), table.wrenches().middleCols(10, 5));
}

TEST(Wrench, ATableOfSomeElementsGathersWhatTheWholeTableGathers) {
  // A few sets of a big scan build the wrenches of their own elements alone: the same columns,
  // bit for bit, by element id, in whatever order the elements were listed.
  const Model pawn = load_model(test::dataset("pawn-312.off"));
  const ContactSettings settings = friction(0.3, 6);
  const TorqueFrame frame = torque_frame(pawn, settings);
  const WrenchTable whole(element_contacts(pawn), 3, settings, frame);
  const std::vector<int> some{pawn.element_count() - 1, 40, 3, 17};
  const WrenchTable part = WrenchTable::of_elements(pawn, some, settings, frame);
  EXPECT_EQ(part.contact_count(), 4);
  EXPECT_EQ(part.wrenches().cols(), 4 * 6);
  for (const std::vector<int>& set : {std::vector<int>{3, 17, 40}, std::vector<int>{pawn.element_count() - 1, 3}}) {
    Eigen::MatrixXd expected, gathered;
    whole.gather(set, expected);
    part.gather(set, gathered);
    EXPECT_EQ(gathered, expected);
  }
}

TEST(Wrench, SettingsValidationNamesTheBadValue) {
  ContactSettings settings;
  settings.mu = -0.1;
  try {
    settings.validate();
    FAIL() << "negative mu accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("-0.1"), std::string::npos);
  }
  settings = ContactSettings{};
  settings.cone_edges = 2;
  EXPECT_THROW(settings.validate(), std::invalid_argument);
  settings = ContactSettings{};
  settings.lambda = 0.0;
  EXPECT_THROW(settings.validate(), std::invalid_argument);
  settings = ContactSettings{};
  settings.mu = std::nan("");
  EXPECT_THROW(settings.validate(), std::invalid_argument);
}
