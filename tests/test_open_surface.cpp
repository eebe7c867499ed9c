// Open surfaces (--allow-open, issue 22 item 5): a box without its lid, made here, against the
// closed box it comes from where the two must agree (the same triangles with the same torque
// origin give the same wrenches); its area centroid, the refusals and the flip.
#include "test_support.h"

#include <api/requests.h>
#include <holdfast/case_settings.h>
#include <holdfast/contact.h>
#include <holdfast/errors.h>
#include <holdfast/model.h>
#include <holdfast/model_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace holdfast {
namespace {

using nlohmann::json;
using namespace test;

// The box [0,1]^3, wound outward; triangles 2 and 3 are the lid (z = 1).
std::vector<Eigen::Vector3d> box_vertices() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}
std::vector<std::array<int, 3>> box_triangles() {
  return {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
}
std::vector<std::array<int, 3>> lidless_triangles() {
  auto triangles = box_triangles();
  triangles.erase(triangles.begin() + 2, triangles.begin() + 4);
  return triangles;
}
// Element e of the lidless box is element closed_id(e) of the closed one.
int closed_id(int e) { return e < 2 ? e : e + 2; }

std::string off_text(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles) {
  std::string text = "OFF\n" + std::to_string(vertices.size()) + " " + std::to_string(triangles.size()) + " 0\n";
  for (const auto& v : vertices) text += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : triangles) text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return text;
}

std::string lidless_file() {
  const std::string path = test::temp_dir() + "/lidless.off";
  test::write_text(path, off_text(box_vertices(), lidless_triangles()));
  return path;
}

api::ModelSource lidless_source() {
  return api::model_source(Model::mesh(box_vertices(), lidless_triangles(), "lidless"), "lidless");
}
api::ModelSource closed_source() { return api::model_source(Model::mesh(box_vertices(), box_triangles(), "box"), "box"); }

TEST(OpenSurface, ModelKeepsTheFilesNormalsAndTheAreaCentroid) {
  const Model open = Model::mesh(box_vertices(), lidless_triangles(), "lidless");
  const Model closed = Model::mesh(box_vertices(), box_triangles(), "box");
  EXPECT_FALSE(open.closed());
  EXPECT_TRUE(closed.closed());
  EXPECT_EQ(open.boundary_edges(), 4);  // the rim
  EXPECT_EQ(open.element_count(), 10);
  // Wound outward as the closed box is: the same inward normals, triangle for triangle.
  for (int e = 0; e < open.element_count(); ++e) {
    EXPECT_LT((open.inward_normal(e) - closed.inward_normal(closed_id(e))).norm(), 1e-15) << e;
  }
  // Five unit squares: the base's centre at z = 0, the four walls' at z = 1/2.
  EXPECT_LT((open.centroid() - Eigen::Vector3d(0.5, 0.5, 0.4)).norm(), 1e-15);
  EXPECT_EQ(open.content(), 0.0);
  // Flipped, every normal turns; flipping a closed model is refused.
  const Model flipped = open.with_normals_flipped();
  EXPECT_TRUE(flipped.reversed());
  for (int e = 0; e < open.element_count(); ++e) EXPECT_EQ(flipped.inward_normal(e), -open.inward_normal(e));
  EXPECT_THROW(closed.with_normals_flipped(), std::invalid_argument);
  // Refinement keeps the surface open, and flipped.
  const Model finer = refine(flipped, 1);
  EXPECT_FALSE(finer.closed());
  EXPECT_EQ(finer.boundary_edges(), 8);
  EXPECT_TRUE(finer.reversed());
  EXPECT_LT((finer.inward_normal(4 * 3) - flipped.inward_normal(3)).norm(), 1e-15);
}

TEST(OpenSurface, RefusedWithoutTheOptionNamingIt) {
  const Model open = Model::mesh(box_vertices(), lidless_triangles(), "lidless.off");
  const test::Caught caught = test::input_error([&] { torque_frame(open, ContactSettings{}); });
  EXPECT_TRUE(contains(caught.message, "lidless.off")) << caught.message;
  EXPECT_TRUE(contains(caught.message, "not closed: 4 boundary edges")) << caught.message;
  EXPECT_TRUE(contains(caught.message, "--allow-open")) << caught.message;
  const std::string path = lidless_file();
  expect_usage_error({"evaluate", path, "--elements", "0,2,4,6"}, {path, "not closed", "--allow-open"});
  expect_usage_error({"search", path, "--points", "4"}, {path, "not closed", "--allow-open"});
}

TEST(OpenSurface, InconsistentOrNonManifoldStaysRefused) {
  auto misoriented = lidless_triangles();
  std::swap(misoriented[5][1], misoriented[5][2]);
  const std::string bad = test::temp_dir() + "/misoriented-open.off";
  test::write_text(bad, off_text(box_vertices(), misoriented));
  expect_usage_error({"evaluate", bad, "--elements", "0,2,4", "--allow-open"}, {bad, "not consistently oriented"});
  // A fin on the rim's edge 4-5: that edge has three triangles.
  auto vertices = box_vertices();
  vertices.emplace_back(0.5, -1, 1.5);
  auto fin = box_triangles();
  fin.push_back({4, 5, 8});
  const std::string nonmanifold = test::temp_dir() + "/fin.off";
  test::write_text(nonmanifold, off_text(vertices, fin));
  expect_usage_error({"search", nonmanifold, "--points", "4", "--allow-open"}, {nonmanifold, "non-manifold"});
}

TEST(OpenSurface, EvaluatesAsTheClosedBoxAboutTheSameOrigin) {
  // Same triangles, same vertices (so the same rho), same origin: the same wrenches and qualities.
  const std::vector<std::vector<int>> sets = {{0, 2, 4, 6, 8}, {1, 3, 5, 7, 9, 0}, {0, 2, 3, 4, 6, 8, 9}};
  for (const double mu : {0.0, 0.3}) {
    for (const auto& set : sets) {
      std::vector<int> in_closed;
      for (int e : set) in_closed.push_back(closed_id(e));
      const std::string where = "mu " + std::to_string(mu) + ", set of " + std::to_string(set.size());
      const json open = api::evaluate(lidless_source(), set,
                                      {{"allow-open", "true"}, {"torque-origin", "0.5,0.5,0.5"}, {"mu", std::to_string(mu)}});
      const json closed = api::evaluate(closed_source(), in_closed, {{"mu", std::to_string(mu)}});
      for (const char* key : {"q1", "q2", "q3", "signed_q1", "rho", "lambda"}) {
        EXPECT_NEAR(open.at(key).get<double>(), closed.at(key).get<double>(), 1e-12) << key << ", " << where;
      }
      EXPECT_EQ(open.at("force_closure"), closed.at("force_closure")) << where;
      EXPECT_EQ(open.at("open_surface").at("boundary_edges"), 4);
      EXPECT_FALSE(closed.contains("open_surface"));
    }
  }
  // By default torques are taken about the area centroid, and rho from it.
  const json about_centroid = api::evaluate(lidless_source(), {0, 2, 4, 6, 8}, {{"allow-open", "true"}});
  EXPECT_EQ(about_centroid.at("torque_origin"), json({0.5, 0.5, 0.4}));
  EXPECT_NEAR(about_centroid.at("rho").get<double>(), std::sqrt(0.25 + 0.25 + 0.36), 1e-15);
}

TEST(OpenSurface, SearchFindsTheClosedBoxsOptimumAmongTheSameTriangles) {
  std::string candidates;
  for (int e = 0; e < 10; ++e) candidates += (e ? "," : "") + std::to_string(closed_id(e));
  const api::Request common = {{"points", "4"}, {"mu", "0.5"}, {"solver", "exhaustive"}, {"torque-origin", "0.5,0.5,0.5"}};
  api::Request open_request = common, closed_request = common;
  open_request["allow-open"] = "true";
  closed_request["candidates"] = candidates;
  const json open = api::search(lidless_source(), open_request);
  const json closed = api::search(closed_source(), closed_request);
  EXPECT_NEAR(open.at("q1").get<double>(), closed.at("q1").get<double>(), 1e-12);
  EXPECT_GT(open.at("q1").get<double>(), 0.0);
  std::vector<int> mapped;
  for (int e : open.at("elements").get<std::vector<int>>()) mapped.push_back(closed_id(e));
  // The optimum found in the open box is one of the closed box's optima: its Q1 there is the same.
  const json again = api::evaluate(closed_source(), mapped, {{"mu", "0.5"}});
  EXPECT_NEAR(again.at("q1").get<double>(), closed.at("q1").get<double>(), 1e-12);
}

TEST(OpenSurface, FlipTurnsTheContactsAndKeepsFrictionlessQ1) {
  // Frictionless, the flip negates every wrench: the hull is reflected through the origin, so Q1
  // stays; the normals printed are the turned ones.
  const std::vector<int> set = {0, 2, 4, 6, 8, 5, 9};
  const api::Request as_wound = {{"allow-open", "true"}, {"mu", "0"}};
  api::Request flipped = as_wound;
  flipped["flip-normals"] = "true";
  const json a = api::evaluate(lidless_source(), set, as_wound);
  const json b = api::evaluate(lidless_source(), set, flipped);
  EXPECT_NEAR(a.at("q1").get<double>(), b.at("q1").get<double>(), 1e-12);
  EXPECT_EQ(b.at("open_surface").at("normals"), "flipped");
  ASSERT_EQ(a.at("contacts").size(), set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto na = a.at("contacts")[i].at("normal").get<std::vector<double>>();
    const auto nb = b.at("contacts")[i].at("normal").get<std::vector<double>>();
    for (int k = 0; k < 3; ++k) EXPECT_EQ(nb[k], -na[k] + 0.0) << i;
  }
  const std::string path = lidless_file();
  expect_usage_error({"evaluate", path, "--elements", "0,2,4", "--flip-normals"}, {"--flip-normals", "--allow-open"});
  const std::string cube = test::dataset("cube.off");
  expect_usage_error({"evaluate", cube, "--elements", "0,2,4", "--allow-open", "--flip-normals"},
                     {"--flip-normals", "closed"});
}

// With friction the flip turns each cone's axis, and its edges n + mu (cos a t1 + sin a t2) become
// -n + mu (cos a t1 - sin a t2): the old edges negated exactly when the angles a + pi are among
// the -a, i.e. for an even number of edges. Then every wrench is negated and Q1 stays; with an
// odd number the cones differ, and so does Q1.
TEST(OpenSurface, FlipKeepsQ1WithAnEvenNumberOfConeEdges) {
  const std::string path = test::shared_mesh("teapot.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/meshes is missing";
  const auto teapot = api::load_model_source(path);
  const std::vector<int> set = {1125, 1222, 2310, 2642, 3200, 3590, 6181};
  for (const char* edges : {"8", "5"}) {
    const api::Request as_wound = {{"allow-open", "true"}, {"mu", "0.3"}, {"cone-edges", edges}, {"quality", "q1"}};
    api::Request flipped = as_wound;
    flipped["flip-normals"] = "true";
    const double a = api::evaluate(teapot, set, as_wound).at("q1");
    const double b = api::evaluate(teapot, set, flipped).at("q1");
    ASSERT_GT(a, 0.0);
    if (std::string(edges) == "8") {
      EXPECT_NEAR(b, a, 1e-12 * a);
    } else {
      EXPECT_GT(std::abs(b - a), 1e-3 * a) << a << " " << b;
    }
  }
}

TEST(OpenSurface, InfoSaysWhatAllowOpenUses) {
  const std::string path = lidless_file();
  const test::CliRun text = run_cli({"info", path});
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "--allow-open")) << text.out;
  EXPECT_TRUE(contains(text.out, "counter-clockwise")) << text.out;
  EXPECT_TRUE(contains(text.out, "--flip-normals")) << text.out;
  EXPECT_TRUE(contains(text.out, "centroid        (0.5, 0.5, 0.4)")) << text.out;
  const test::CliRun as_json = run_cli({"info", path, "--json", "--allow-open", "--flip-normals"});
  ASSERT_EQ(as_json.status, 0) << as_json.err;
  const json info = json::parse(as_json.out);
  EXPECT_EQ(info.at("closed"), false);
  EXPECT_EQ(info.at("boundary_edges"), 4);
  EXPECT_EQ(info.at("centroid"), json({0.5, 0.5, 0.4}));
  EXPECT_NEAR(info.at("rho").get<double>(), std::sqrt(0.86), 1e-15);
  EXPECT_EQ(info.at("open_surface").at("normals"), "flipped");
  // The command line takes the same flags and gives what the library gives.
  const test::CliRun evaluated = run_cli({"evaluate", path, "--elements", "0,2,4,6,8", "--allow-open", "--json"});
  ASSERT_EQ(evaluated.status, 0) << evaluated.err;
  const json library = api::evaluate(api::load_model_source(path), {0, 2, 4, 6, 8}, {{"allow-open", "true"}});
  EXPECT_EQ(json::parse(evaluated.out).at("q1"), library.at("q1"));
}

TEST(OpenSurface, SharedTeapotIsTakenWithTheOption) {
  const std::string path = test::shared_mesh("teapot.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/meshes is missing";
  expect_usage_error({"evaluate", path, "--elements", "0,100,2000,3000,4000,5000,6000"},
                     {path, "not closed: 1036 boundary edges", "--allow-open"});
  const test::CliRun run =
      run_cli({"evaluate", path, "--elements", "0,100,2000,3000,4000,5000,6000", "--allow-open", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const json result = json::parse(run.out);
  const Model teapot = load_model(path);
  EXPECT_EQ(teapot.element_count(), 6320);  // SOURCES.md
  EXPECT_FALSE(teapot.closed());
  // The area centroid, computed here from the triangles.
  double area = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int t = 0; t < teapot.element_count(); ++t) {
    area += teapot.element_size(t);
    moment += teapot.element_size(t) * teapot.centre(t);
  }
  const auto origin = result.at("torque_origin").get<std::vector<double>>();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(origin[k], moment[k] / area, 1e-9 * teapot.radius_about(teapot.centroid()));
}

}  // namespace
}  // namespace holdfast
