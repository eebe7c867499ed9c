// The task factor (task_factor.h) against independent computations: the wrench set's points
// (0 and W, or the Minkowski sum's enumerated sums) hulled by qhull here and the ray cast
// against its facets here, and the LP check's ray LP per task wrench (Ipopt); closed forms on
// the square; invariance to the model's size and placement; searches with --measure task, and
// search --verify's check of the factor.
#include "test_support.h"

#include <api/verification.h>
#include <check/task_check.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quiet_qhull.h>
#include <holdfast/random.h>
#include <holdfast/task_factor.h>
#include <registry.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>
#include <fstream>

using namespace holdfast;

namespace {

// The points whose hull is the wrench set: 0 and every column (l1), or every sum of one point
// per contact from {0, its edges} (linf), by recursion.
void add_sums(const Eigen::MatrixXd& w, int k, int contact, const Eigen::VectorXd& partial,
              std::vector<Eigen::VectorXd>& out) {
  if (contact * k == w.cols()) {
    out.push_back(partial);
    return;
  }
  add_sums(w, k, contact + 1, partial, out);
  for (int j = 0; j < k; ++j) add_sums(w, k, contact + 1, partial + w.col(contact * k + j), out);
}

Eigen::MatrixXd set_points(const Eigen::MatrixXd& w, ForceNorm norm, int k) {
  std::vector<Eigen::VectorXd> points;
  if (norm == ForceNorm::linf) {
    add_sums(w, k, 0, Eigen::VectorXd::Zero(w.rows()), points);
  } else {
    points.push_back(Eigen::VectorXd::Zero(w.rows()));
    for (Eigen::Index j = 0; j < w.cols(); ++j) points.push_back(w.col(j));
  }
  Eigen::MatrixXd out(w.rows(), static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

// The ray from the origin along t against qhull's triangulated facets ('Qt'): the first plane it
// leaves through. Empty when the set is flat (qhull refuses it).
std::optional<double> brute_force_ray(const Eigen::MatrixXd& w, ForceNorm norm, int k, const Eigen::VectorXd& t) {
  const Eigen::MatrixXd points = set_points(w, norm, k);
  const Eigen::MatrixXd centred = points.colwise() - points.rowwise().mean();
  const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  if (singular(singular.size() - 1) <= 1e-9 * singular(0)) return std::nullopt;
  std::optional<QuietQhull> hull;
  try {
    hull.emplace(points, "Qt");
  } catch (const orgQhull::QhullError&) {
    return std::nullopt;
  }
  orgQhull::Qhull& qhull = hull->qhull();
  const double scale = std::sqrt(points.colwise().squaredNorm().maxCoeff());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& facet : qhull.facetList()) {
    Eigen::VectorXd normal(points.rows());
    for (Eigen::Index i = 0; i < normal.size(); ++i) normal(i) = facet.hyperplane().coordinates()[i];
    const double along = normal.dot(t);
    if (along <= 1e-12 * t.norm()) continue;
    const double offset = std::max(0.0, -facet.hyperplane().offset());
    best = std::min(best, offset <= 1e-12 * scale ? 0.0 : offset / along);
  }
  return best;
}

Eigen::MatrixXd gathered(const Problem& problem, std::vector<int> set) {
  std::sort(set.begin(), set.end());
  Eigen::MatrixXd w;
  problem.wrenches().gather(set, w);
  return w;
}

void expect_close(double actual, double expected, double floor, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-7 * std::abs(expected) + floor) << what;
}

Eigen::VectorXd random_task(Rng& rng, int d) {
  Eigen::VectorXd t(d);
  for (int i = 0; i < d; ++i) t(i) = rng.uniform() - 0.5;
  return t;
}

struct Entry {
  std::string name;
  double mu;
  int cone_edges;
  int points;  // linf: (k + 1)^m sums enumerated here (at most 125 in 6D, whose hulls are slow)
};

const std::vector<Entry>& models() {
  static const std::vector<Entry> all = {
      {"square.xy", 0.5, 8, 4},          {"triangle.xy", 0.2, 8, 3},          {"lshape.xy", 0.3, 8, 5},
      {"rectangle-3x1.xy", 0.0, 8, 4},   {"rectangle-3x1-256.xy", 0.4, 8, 5}, {"ellipse-2x1-400.xy", 0.1, 8, 4},
      {"cube.off", 0.3, 4, 3},           {"tetrahedron.off", 0.5, 4, 3},      {"octahedron.off", 0.0, 8, 6},
      {"dodecahedron-60.off", 0.2, 4, 3}, {"dodecahedron-960.off", 0.3, 3, 3}, {"pawn-312.off", 0.4, 4, 3},
      {"pawn-1248.off", 0.2, 3, 3},      {"tetrahedron-256.off", 0.25, 4, 3},
  };
  return all;
}

ContactSettings settings_of(double mu, int cone_edges, ForceNorm norm) {
  ContactSettings settings = test::contact_settings(mu, cone_edges);
  settings.force_norm = norm;
  return settings;
}

}  // namespace

TEST(TaskFactor, AgreesWithTheBruteForceHullAndTheRayLpOnEveryModel) {
  int resisted = 0, refused = 0, flat = 0, not_closure_but_resisted = 0;
  for (const auto& entry : models()) {
    const auto model = test::shared_dataset(entry.name);
    for (ForceNorm norm : {ForceNorm::l1, ForceNorm::linf}) {
      const Problem problem(model, settings_of(entry.mu, entry.cone_edges, norm), 1, Measure::q1, {},
                            NonClosureRanking::signed_q1, Kernel::fast, QualityParts::ball_only);
      const int k = problem.wrenches().edges_per_contact();
      const int d = problem.wrenches().wrench_dimension();
      Rng rng(17);
      for (int m = 1; m <= entry.points; ++m) {
        const std::vector<int> set = test::random_subset(rng, model->element_count(), m);
        const Eigen::MatrixXd w = gathered(problem, set);
        const double scale = test::largest_norm(w);
        const bool closure = problem.report(set).force_closure;
        Eigen::MatrixXd tasks(d, 3);
        for (int j = 0; j < 3; ++j) tasks.col(j) = random_task(rng, d);
        // Toward a contact's normal wrench: resisted even by a set that is not force closure.
        tasks.col(2) = w.col(0) + 1e-3 * tasks.col(2);
        // One batch of Ipopt ray LPs for the three task wrenches.
        const check::TaskCheck lp = check::check_task_factor(w, tasks, 0.0, norm == ForceNorm::linf ? k : 0);
        ASSERT_EQ(lp.rays.size(), 3u);
        for (int j = 0; j < 3; ++j) {
          const Eigen::VectorXd t = tasks.col(j);
          const std::string what = entry.name + " " + to_string(norm) + " m=" + std::to_string(m) + " task " +
                                   std::to_string(j);
          const double fast = task_ray(w, norm, k, t, Kernel::fast);
          const double hull = task_ray(w, norm, k, t, Kernel::hull);
          const double floor = 1e-10 * scale / t.norm();
          expect_close(hull, fast, floor, what + " (hull kernel)");
          const std::optional<double> brute = brute_force_ray(w, norm, k, t);
          if (brute) {
            expect_close(fast, *brute, floor, what + " (brute-force hull)");
          } else {
            ++flat;
          }
          // The LP's floor is wider (task_check.h): its dual bound on flat sets.
          expect_close(lp.rays[j], fast, 1e-8 * scale / t.norm(), what + " (ray LP)");
          (fast > 0.0 ? resisted : refused) += 1;
          if (fast > 0.0 && !closure) ++not_closure_but_resisted;
        }
      }
    }
  }
  EXPECT_GT(resisted, 60);
  EXPECT_GT(refused, 20);
  EXPECT_GT(flat, 5);
  EXPECT_GT(not_closure_but_resisted, 10);
}

TEST(TaskFactor, ClosedFormsOnTheSquare) {
  // Unit square, the four edge midpoints, lambda 1 (SPEC's done-when set). With mu 0.5 each
  // contact has edges n +- 0.5 t of torque +-0.25; an upward force: l1 1 (the bottom contact's
  // two edges), linf 2 (h(e_y) = 1 + 0.5 + 0 + 0.5, reached); a pure torque: l1 0.25 (= Q1),
  // linf 1 (four edges of torque 0.25 whose forces cancel). Frictionless, the set is the square
  // |fx| + |fy| <= 1 (l1) or the box max(|fx|, |fy|) <= 1 (linf) in the torque-free plane: a
  // torque lies outside its span (0).
  const auto square = test::shared_dataset("square.xy");
  struct Case {
    double mu;
    ForceNorm norm;
    Eigen::Vector3d task;
    double expected;
  };
  const std::vector<Case> cases = {
      {0.5, ForceNorm::l1, {0, 1, 0}, 1.0},     {0.5, ForceNorm::linf, {0, 1, 0}, 2.0},
      {0.5, ForceNorm::l1, {0, 0, 1}, 0.25},    {0.5, ForceNorm::linf, {0, 0, 1}, 1.0},
      {0.5, ForceNorm::l1, {0, -2, 0}, 0.5},    {0.0, ForceNorm::l1, {1, 1, 0}, 0.5},
      {0.0, ForceNorm::linf, {1, 1, 0}, 1.0},   {0.0, ForceNorm::l1, {2, -0.5, 0}, 0.4},
      {0.0, ForceNorm::linf, {2, -0.5, 0}, 0.5}, {0.0, ForceNorm::l1, {0, 0, 1}, 0.0},
      {0.0, ForceNorm::l1, {1, 0, 1e-3}, 0.0},
  };
  for (const auto& c : cases) {
    ContactSettings settings = settings_of(c.mu, 8, c.norm);
    settings.lambda = 1.0;
    settings.task = {{c.task.x(), c.task.y(), c.task.z()}};
    for (Kernel kernel : {Kernel::fast, Kernel::hull}) {
      const Problem problem(square, settings, 4, Measure::q1, {}, NonClosureRanking::signed_q1, kernel);
      const Quality quality = problem.report({0, 1, 2, 3});
      ASSERT_TRUE(quality.task_factor.has_value());
      EXPECT_NEAR(*quality.task_factor, c.expected, 1e-12)
          << "mu " << c.mu << " " << to_string(c.norm) << " task " << c.task.transpose() << " " << to_string(kernel);
      EXPECT_EQ(quality.task_wrench, 0);
    }
  }
  // Two task wrenches: the torque limits (index 1); the weight pointing down, through the
  // centroid, is the downward force (the top contact pushes down: 1).
  ContactSettings settings = settings_of(0.5, 8, ForceNorm::l1);
  settings.lambda = 1.0;
  settings.task = {{0, 1, 0}, {0, 0, 1}};
  settings.gravity = Eigen::Vector3d(0, -3, 0);
  const Quality both = Problem(square, settings, 4).report({0, 1, 2, 3});
  EXPECT_NEAR(*both.task_factor, 0.25, 1e-12);
  EXPECT_EQ(both.task_wrench, 1);
  settings.task.clear();
  const Quality weight = Problem(square, settings, 4).report({0, 1, 2, 3});
  EXPECT_NEAR(*weight.task_factor, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(weight.task_wrench, 0);
  // Without a task nothing is reported.
  settings.gravity.reset();
  EXPECT_FALSE(Problem(square, settings, 4).report({0, 1, 2, 3}).task_factor.has_value());
}

TEST(TaskFactor, InvariantToTheModelsSizeAndPlacement) {
  // Scaled by c, rotated by R and moved, with lambda auto: the same wrench set, so the same factor
  // for the task's force turned by R and its torque times c (a torque's arm grows with the model).
  struct Move {
    std::string name;
    Eigen::Matrix3d rotation;
    double scale;
  };
  const std::vector<Move> moves = {
      {"lshape.xy", test::rotation(0.7, Eigen::Vector3d::UnitZ()), 2.5},
      {"ellipse-2x1-400.xy", test::rotation(-1.1, Eigen::Vector3d::UnitZ()), 0.03},
      {"pawn-312.off", Eigen::Matrix3d::Identity(), 40.0},  // 3D: a rotation turns the cones (SPEC 2)
  };
  for (const auto& move : moves) {
    const auto model = test::shared_dataset(move.name);
    const int dimension = model->dimension();
    const Model moved = test::transformed(*model, move.rotation, Eigen::Vector3d(3.0, -2.0, dimension == 3 ? 1.0 : 0.0),
                                          move.scale);
    for (ForceNorm norm : {ForceNorm::l1, ForceNorm::linf}) {
      Rng rng(23);
      ContactSettings a = settings_of(0.3, 4, norm), b = a;
      for (int j = 0; j < 2; ++j) {
        const Eigen::VectorXd t = random_task(rng, dimension == 2 ? 3 : 6);
        std::vector<double> line(t.data(), t.data() + t.size()), turned = line;
        if (dimension == 2) {
          const Eigen::Vector3d force = move.rotation * Eigen::Vector3d(t(0), t(1), 0.0);
          turned = {force.x(), force.y(), t(2) * move.scale};
        } else {
          for (int i = 3; i < 6; ++i) turned[i] = t(i) * move.scale;
        }
        a.task.push_back(line);
        b.task.push_back(turned);
      }
      const Eigen::Vector3d weight(0.1, -1.0, dimension == 2 ? 0.0 : 0.4);
      a.gravity = weight;
      b.gravity = move.rotation * weight;
      const Problem pa(model, a, 3, Measure::q1, {}, NonClosureRanking::signed_q1, Kernel::fast, QualityParts::ball_only);
      const Problem pb(std::make_shared<const Model>(moved), b, 3, Measure::q1, {}, NonClosureRanking::signed_q1,
                       Kernel::fast, QualityParts::ball_only);
      int resisted = 0;
      for (int trial = 0; trial < 12; ++trial) {
        const std::vector<int> set = test::random_subset(rng, model->element_count(), 4);
        const Quality qa = pa.report(set), qb = pb.report(set);
        ASSERT_TRUE(qa.task_factor && qb.task_factor);
        expect_close(*qb.task_factor, *qa.task_factor, 1e-12, move.name + " " + to_string(norm));
        if (*qa.task_factor > 1e-9) {
          EXPECT_EQ(qa.task_wrench, qb.task_wrench) << move.name;
        }
        resisted += *qa.task_factor > 0.0 ? 1 : 0;
      }
      EXPECT_GT(resisted, 0) << move.name << " " << to_string(norm);
    }
  }
}

TEST(TaskFactor, EverySolverMaximisesIt) {
  // --measure task with every solver: the result's factor is its set's, positive, and no solver
  // ends below the best of a few random sets (each starts from such sets or visits them).
  const auto model = std::make_shared<const Model>(refine(load_model(test::dataset("lshape.xy")), 1));
  for (ForceNorm norm : {ForceNorm::l1, ForceNorm::linf}) {
    ContactSettings settings = settings_of(0.3, 8, norm);
    settings.task = {{0, 1, 0}, {1, 0, 0.2}};
    settings.gravity = Eigen::Vector3d(0, -1, 0);
    const Problem problem(model, settings, 3, Measure::task, {}, NonClosureRanking::signed_q1, Kernel::fast,
                          QualityParts::ball_only);
    for (const auto& entry : solver_registry()) {
      const Result result = make_solver(entry.id, {})->solve(problem, Termination{});
      const std::string what = entry.id + " " + to_string(norm);
      ASSERT_TRUE(result.quality.task_factor.has_value()) << what;
      EXPECT_GT(*result.quality.task_factor, 0.0) << what;
      if (result.contacts.size() == result.elements.size() &&
          std::all_of(result.contacts.begin(), result.contacts.end(),
                      [&](const Contact& c) { return c.point == model->centre(c.element); })) {
        EXPECT_DOUBLE_EQ(*result.quality.task_factor, *problem.report(result.elements).task_factor) << what;
      }
    }
    // Exhaustive finds the largest factor: no set of 3 beats it.
    const Result best = make_solver("exhaustive", {})->solve(problem, Termination{});
    Rng rng(9);
    for (int trial = 0; trial < 200; ++trial) {
      const Quality q = problem.report(test::random_subset(rng, model->element_count(), 3));
      EXPECT_LE(*q.task_factor, *best.quality.task_factor * (1 + 1e-12));
    }
  }
  // A search for the task factor needs a task.
  EXPECT_THROW(Problem(model, test::contact_settings(0.3), 3, Measure::task), std::invalid_argument);
}

TEST(TaskFactor, ScalesInverselyWithTheTaskFromTinyToHuge) {
  // s(c t) = s(t) / c for every c: the factor comes from t's direction and length without forming
  // |t| (whose square overflowed from 1e154, and which was infinite near 1e308: an internal
  // error under the fast kernel, a factor of 0 under the hull's); tasks beyond 1e-250 .. finite
  // are refused by name.
  const std::string square = test::dataset("square.xy");
  auto factor = [&](const std::vector<std::string>& task, const std::string& kernel) {
    std::vector<std::string> args = {"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda", "1",
                                     "--kernel", kernel, "--json"};
    args.insert(args.end(), task.begin(), task.end());
    const test::CliRun run = test::run_cli(args);
    EXPECT_EQ(run.status, 0) << run.err;
    return run.status == 0 ? nlohmann::json::parse(run.out)["task_factor"].get<double>() : 0.0;
  };
  const std::string dir = test::temp_dir();
  for (const std::string kernel : {"fast", "hull"}) {
    const double unit = factor({"--gravity", "0.6,-0.8"}, kernel);
    ASSERT_GT(unit, 0.0) << kernel;
    for (const double c : {1e-240, 1e-160, 1e160, 1e200, 1e300}) {
      std::ostringstream weight;
      weight.precision(17);
      weight << 0.6 * c << "," << -0.8 * c;
      EXPECT_NEAR(factor({"--gravity", weight.str()}, kernel) * c, unit, 1e-12 * unit) << kernel << " c " << c;
    }
    const std::string huge = dir + "/huge.txt";
    test::write_text(huge, "1e308 -1e308 0.5e308\n");
    const std::string plain = dir + "/plain.txt";
    test::write_text(plain, "1 -1 0.5\n");
    EXPECT_NEAR(factor({"--task", huge}, kernel) * 1e308, factor({"--task", plain}, kernel),
                1e-6 * factor({"--task", plain}, kernel))  // 1e-308 and below are subnormal: fewer digits
        << kernel;
  }
  const test::CliRun verified = test::run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda",
                                               "1", "--gravity", "6e199,-8e199", "--verify"});
  EXPECT_EQ(verified.status, 0) << verified.out << verified.err;  // the LP check's rays as well
  EXPECT_TRUE(test::contains(verified.out, "(ray LPs, task wrench 0): AGREE")) << verified.out;
  const std::string tiny = dir + "/tiny.txt";
  test::write_text(tiny, "1 0 0\n1e-300 0 0\n");
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--task", tiny}, {"--task", "wrench 2", "small"});
  const std::string beyond = dir + "/beyond.txt";
  test::write_text(beyond, "0 0 1.7e308\n");
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--lambda", "2", "--task", beyond},
                           {"--task", "wrench 1", "large"});
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--gravity", "1e-300,0"}, {"--gravity", "small"});
}

TEST(TaskFactor, TaskFileErrorsNameTheFileAndLine) {
  const std::string dir = test::temp_dir();
  const std::string square = test::dataset("square.xy");
  struct Bad {
    std::string text;
    std::string part;
  };
  const std::vector<Bad> bad = {
      {"0 1 0\n1 2\n", ":2"},            {"0 1 0\n1 2 x\n", ":2"},
      {"# weight\n0 1 0 0 0 0\n0 1 0\n", ":3"}, {"0 0 0\n", ":1"},
      {"# nothing\n\n", "no task wrench"}, {"1 2 nan\n", ":1"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = dir + "/bad" + std::to_string(i) + ".txt";
    test::write_text(path, bad[i].text);
    test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--task", path}, {path, bad[i].part});
  }
  const std::string six = dir + "/six.txt";
  test::write_text(six, "0 1 0 0 0 0\n");
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--task", six}, {six, "2D model takes 3"});
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--task", dir + "/missing.txt"},
                           {"missing.txt"});
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--gravity", "0,0,-1"}, {"--gravity"});
  test::expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--gravity", "0,0"}, {"--gravity", "zero"});
  test::expect_usage_error({"search", square, "--points", "3", "--measure", "task"}, {"--measure task", "--task"});
}

TEST(TaskFactor, EveryResultReportsIt) {
  const std::string dir = test::temp_dir();
  const std::string square = test::dataset("square.xy");
  const std::string task = dir + "/task.txt";
  test::write_text(task, "# an upward push, then a torque\n0 1 0\n\n0, 0, 1  # about the centroid\n");
  const std::vector<std::string> common = {"--mu", "0.5", "--lambda", "1", "--task", task, "--json"};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), common.begin(), common.end());
    return test::run_cli(args);
  };
  const auto evaluate = with({"evaluate", square, "--elements", "0,1,2,3"});
  ASSERT_EQ(evaluate.status, 0) << evaluate.err;
  const auto json = nlohmann::json::parse(evaluate.out);
  EXPECT_NEAR(json.at("task_factor").get<double>(), 0.25, 1e-12);
  EXPECT_EQ(json.at("task_wrench").get<int>(), 1);
  const auto check = with({"check", square, "--elements", "0,1,2,3"});
  ASSERT_EQ(check.status, 0) << check.err << check.out;
  const auto checked = nlohmann::json::parse(check.out);
  EXPECT_TRUE(checked.at("task_check").at("agrees").get<bool>());
  EXPECT_NEAR(checked.at("task_check").at("lp_task_factor").get<double>(), 0.25, 1e-7);
  const auto search = with({"search", square, "--points", "4", "--measure", "task", "--quality", "q1"});
  ASSERT_EQ(search.status, 0) << search.err;
  EXPECT_NEAR(nlohmann::json::parse(search.out).at("task_factor").get<double>(), 0.25, 1e-12);
  const std::string sets = dir + "/sets.txt";
  test::write_text(sets, "0 1 2 3\n0 1\n");
  const auto batch = test::run_cli({"evaluate", square, "--sets", sets, "--mu", "0.5", "--lambda", "1", "--task", task});
  ASSERT_EQ(batch.status, 0) << batch.err;
  EXPECT_TRUE(test::contains(batch.out, ",task_factor,task_wrench\n")) << batch.out;
  EXPECT_TRUE(test::contains(batch.out, ",true,0.2")) << batch.out;  // 0.25, to rounding
  // Without a task, no key.
  const auto plain = test::run_cli({"evaluate", square, "--elements", "0,1,2,3", "--json"});
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("task_factor"));
}

TEST(TaskFactor, SweepsSearchForIt) {
  // A sweep with --measure task and --gravity: each run's set is the one a search finds alone.
  const std::string out = test::temp_dir() + "/sweep";
  const std::string lshape = test::dataset("lshape.xy");
  const auto sweep = test::run_cli({"sweep", "--model", lshape, "--solver", "swap", "--solver", "exhaustive", "--points",
                                    "3", "--mu", "0.3", "--measure", "task", "--gravity", "0,-1", "--output", out,
                                    "--quiet"});
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  std::ifstream runs(out + "/runs.jsonl");
  std::string line;
  int rows = 0;
  while (std::getline(runs, line)) {
    const auto row = nlohmann::json::parse(line);
    const std::string solver = row.at("solver").get<std::string>();
    const auto alone = test::run_cli({"search", lshape, "--solver", solver, "--points", "3", "--mu", "0.3", "--measure",
                                      "task", "--gravity", "0,-1", "--json"});
    ASSERT_EQ(alone.status, 0) << alone.err;
    const auto result = nlohmann::json::parse(alone.out);
    EXPECT_EQ(row.at("elements"), result.at("elements")) << line;
    EXPECT_GT(result.at("task_factor").get<double>(), 0.0);
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

TEST(TaskFactor, ASweepConfigGivesTheTaskAsRows) {
  // task = [[...], [...]] in a sweep's TOML: the inline form, as from Python and over HTTP.
  const std::string dir = test::temp_dir();
  const std::string lshape = test::dataset("lshape.xy");
  test::write_text(dir + "/task.toml", "points = [3]\nmu = 0.3\nmeasure = \"task\"\ntask = [[0, -1, 0], [0.5, -1, 0]]\n"
                                       "[[model]]\npath = \"" + lshape + "\"\n[[solver]]\nid = \"exhaustive\"\n");
  const auto sweep = test::run_cli({"sweep", dir + "/task.toml", "--output", dir + "/out", "--quiet"});
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  std::ifstream runs(dir + "/out/runs.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(runs, line));
  const auto row = nlohmann::json::parse(line);
  const auto alone = test::run_cli({"search", lshape, "--solver", "exhaustive", "--points", "3", "--mu", "0.3",
                                    "--measure", "task", "--task", "0,-1,0;0.5,-1,0", "--json"});
  ASSERT_EQ(alone.status, 0) << alone.err;
  const auto result = nlohmann::json::parse(alone.out);
  EXPECT_EQ(row.at("elements"), result.at("elements")) << line;
  EXPECT_EQ(row.at("task_factor"), result.at("task_factor")) << line;
  EXPECT_GT(result.at("task_factor").get<double>(), 0.0);
  test::write_text(dir + "/deep.toml", "points = [3]\ntask = [[[0, -1, 0]]]\n[[model]]\npath = \"" + lshape +
                                       "\"\n[[solver]]\nid = \"swap\"\n");
  const auto deep = test::run_cli({"sweep", dir + "/deep.toml", "--output", dir + "/deep", "--quiet"});
  EXPECT_EQ(deep.status, 2);
  EXPECT_TRUE(test::contains(deep.err, "deep.toml:2")) << deep.err;
}

// search --verify with a task: the reported task factor is checked by a ray LP per task wrench
// (as `check` does), under both norms; the verdict says it agrees, and a falsified factor (above
// or below the true one) is caught. Without a task, no task check.
TEST(TaskFactor, SearchAndEvaluateVerifyCheckIt) {
  const std::string dir = test::temp_dir();
  const std::string square = test::dataset("square.xy");
  const std::string task = dir + "/task.txt";
  test::write_text(task, "0 1 0\n0 0 1\n");
  // search's best set of 4 on the square is its four sides: evaluate checks the same set.
  for (const auto& [command, set_flag, set] : {std::tuple<const char*, const char*, const char*>{"search", "--points", "4"},
                                               {"evaluate", "--elements", "0,1,2,3"}}) {
    for (const char* norm : {"l1", "linf"}) {
      SCOPED_TRACE(std::string(command) + " " + norm);
      const std::vector<std::string> args = {command, square, set_flag, set, "--mu", "0.5", "--lambda", "1", "--task",
                                             task, "--force-norm", norm, "--verify"};
      std::vector<std::string> json_args = args;
      json_args.push_back("--json");
      const auto run = test::run_cli(json_args);
      ASSERT_EQ(run.status, 0) << run.err << run.out;
      const auto json = nlohmann::json::parse(run.out);
      const double factor = json.at("task_factor").get<double>();
      ASSERT_GT(factor, 0.0);
      const auto& verify = json.at("verify");
      EXPECT_TRUE(verify.at("agrees").get<bool>());
      EXPECT_TRUE(verify.at("task_check").at("agrees").get<bool>());
      EXPECT_NEAR(verify.at("task_check").at("lp_task_factor").get<double>(), factor, 1e-7 * factor);
      if (std::string(norm) == "l1") {
        EXPECT_NEAR(factor, 0.25, 1e-12);  // EveryResultReportsIt's closed form
      }
      const auto text = test::run_cli(args);
      ASSERT_EQ(text.status, 0) << text.err;
      EXPECT_TRUE(test::contains(text.out, "task factor")) << text.out;
      EXPECT_TRUE(test::contains(text.out, "(ray LPs, task wrench")) << text.out;
      EXPECT_FALSE(test::contains(text.out, "DISAGREE")) << text.out;
    }
  }
  // A falsified claim, through the function search --verify calls.
  const auto model = std::make_shared<const Model>(load_model(square));
  ContactSettings settings = test::contact_settings(0.5);
  settings.lambda = 1.0;
  settings.task = {{0, 1, 0}, {0, 0, 1}};
  const Problem problem(model, settings, 4, Measure::task);
  Result result = make_solver("swap", {})->solve(problem, Termination{});
  ASSERT_TRUE(result.quality.task_factor);
  const double factor = *result.quality.task_factor;
  const auto agreed = api::verify_task_factor(problem, result);
  ASSERT_TRUE(agreed);
  EXPECT_TRUE(agreed->agrees);
  EXPECT_NEAR(agreed->lp_factor, 0.25, 1e-7);
  for (const double wrong : {1.01 * factor, 0.99 * factor}) {
    result.quality.task_factor = wrong;
    const auto caught = api::verify_task_factor(problem, result);
    ASSERT_TRUE(caught);
    EXPECT_FALSE(caught->agrees) << wrong;
    EXPECT_NEAR(caught->disagreement, factor - wrong, 1e-7);
  }
  // Without a task: no task check, in the API or the JSON.
  result.quality.task_factor.reset();
  EXPECT_FALSE(api::verify_task_factor(problem, result));
  const auto plain = test::run_cli({"search", square, "--points", "4", "--mu", "0.5", "--verify", "--json"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).at("verify").contains("task_check"));
}
