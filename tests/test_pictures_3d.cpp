// 3D result pictures on real meshes (issue 22, item 11): each contact a ball sized to the model
// as well as its arrow, numbered (where to write the number is in the PLY's comments); the
// sampled colour only where it says something (not when every candidate was visited); and
// reports/pictures/render-ply.sh frames the whole model and writes the numbers (skipped without
// gnuplot). The geometry is checked here against the model's own vertices.
#include "test_ply.h"
#include "test_support.h"

#include <holdfast/model_io.h>
#include <report/pictures.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace holdfast;
using namespace holdfast::test;

namespace fs = std::filesystem;

namespace {

report::Rgb face_colour(const Mesh& mesh, int face) {
  const auto colour = mesh.color(mesh.face_handle(face));
  return {colour[0], colour[1], colour[2]};
}

Eigen::Vector3d point(const Mesh& mesh, Mesh::VertexHandle v) {
  const auto p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

double diagonal(const Model& model) {
  Eigen::Vector3d low = model.vertices().front(), high = low;
  for (const auto& v : model.vertices()) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return (high - low).norm();
}

report::ResultPicture picture_of(const Model& model, const std::vector<int>& elements, const std::vector<int>& sampled) {
  report::ResultPicture picture;
  picture.model_label = "test model";
  for (int e : elements) picture.contacts.push_back({model.centre(e), model.inward_normal(e), e});
  picture.sampled = sampled;
  picture.mu = 0.2;
  picture.quality.force_closure = true;
  picture.quality.q1 = 0.125;
  return picture;
}

std::string write_picture(const Model& model, const report::ResultPicture& picture) {
  const std::string path = temp_dir() + "/picture.ply";
  std::ofstream out(path);
  report::write_result_ply(model, picture, out);
  return path;
}

constexpr int kArrowFaces = 60, kMarkerFaces = 20;

}  // namespace

// After each contact's arrow, a closed ball of 20 faces in the chosen colour, centred on the
// contact, its radius a fixed share of the model's diagonal (visible on a mesh of any size),
// wound outward; and a "label k at" comment beyond the arrow's outer end.
TEST(Pictures3d, EachContactIsABallSizedToTheModelAndNumberedBeyondItsArrow) {
  const Model model = load_model(dataset("pawn-1248.off"));
  const std::vector<int> chosen{4, 500, 1000};
  const std::string path = write_picture(model, picture_of(model, chosen, {}));
  const Mesh mesh = read_coloured_ply(path);
  const double size = diagonal(model);
  ASSERT_EQ(static_cast<int>(mesh.n_faces()), model.element_count() + 3 * (kArrowFaces + kMarkerFaces));
  const std::string text = read_text(path);
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const Eigen::Vector3d p = model.centre(chosen[k]), n = model.inward_normal(chosen[k]);
    const int first = model.element_count() + static_cast<int>(k) * (kArrowFaces + kMarkerFaces);
    double arrow_reach = 0;
    for (int f = first; f < first + kArrowFaces; ++f) {
      for (const auto v : mesh.fv_range(mesh.face_handle(f))) arrow_reach = std::max(arrow_reach, (point(mesh, v) - p).norm());
    }
    double radius = -1;
    for (int f = first + kArrowFaces; f < first + kArrowFaces + kMarkerFaces; ++f) {
      EXPECT_EQ(face_colour(mesh, f), report::kChosenColour) << "marker face " << f;
      std::vector<Eigen::Vector3d> corners;
      for (const auto v : mesh.fv_range(mesh.face_handle(f))) corners.push_back(point(mesh, v));
      ASSERT_EQ(corners.size(), 3u);
      for (const auto& c : corners) {
        if (radius < 0) radius = (c - p).norm();
        EXPECT_NEAR((c - p).norm(), radius, 1e-5 * size) << "marker " << k << " is not a ball on its contact";
      }
      const Eigen::Vector3d normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
      EXPECT_GT(normal.dot((corners[0] + corners[1] + corners[2]) / 3 - p), 0) << "marker face " << f << " faces in";
    }
    EXPECT_GT(radius, 0.01 * size);  // about 2 % of the diagonal: seen among 1248 triangles
    EXPECT_LT(radius, 0.05 * size);
    // The number is written beyond the arrow's outer end, outside the surface.
    std::smatch match;
    const std::regex label("comment label " + std::to_string(k + 1) + " at ([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\n");
    ASSERT_TRUE(std::regex_search(text, match, label)) << "no label for contact " << k + 1;
    const Eigen::Vector3d at(std::stod(match[1]), std::stod(match[2]), std::stod(match[3]));
    EXPECT_GT((at - p).norm(), arrow_reach);
    EXPECT_LT((at - p).dot(n), -0.9 * (at - p).norm());  // along the outward normal
  }
}

// On the rocker arm a long search visits every triangle: the sampled colour would cover the whole
// model, so it is left out and a comment says why; when some candidates were not visited it is
// drawn as before.
TEST(Pictures3d, TheSampledColourIsLeftOutWhenEveryCandidateWasVisited) {
  const Model model = load_model(dataset("pawn-312.off"));
  std::vector<int> every(static_cast<std::size_t>(model.element_count()));
  for (int e = 0; e < model.element_count(); ++e) every[static_cast<std::size_t>(e)] = e;
  const std::vector<int> chosen{4, 50, 120, 200};
  auto count_sampled = [&](const std::string& path) {
    const Mesh mesh = read_coloured_ply(path);
    int sampled = 0;
    for (int e = 0; e < model.element_count(); ++e) sampled += face_colour(mesh, e) == report::kSampledColour;
    return sampled;
  };
  const std::string all = write_picture(model, picture_of(model, chosen, every));
  EXPECT_EQ(count_sampled(all), 0);
  EXPECT_TRUE(contains(read_text(all), "comment note every candidate element was sampled"));
  EXPECT_FALSE(contains(read_text(all), "comment colour sampled"));
  // Every candidate of a restricted set visited: the same.
  auto restricted = picture_of(model, chosen, {4, 50, 120, 200, 7});
  restricted.candidates = {4, 50, 120, 200, 7};
  EXPECT_EQ(count_sampled(write_picture(model, restricted)), 0);
  // Some not visited: the visited ones that are not chosen are in the sampled colour.
  const std::string some = write_picture(model, picture_of(model, chosen, {4, 50, 120, 200, 7, 8, 9}));
  EXPECT_EQ(count_sampled(some), 3);
  EXPECT_TRUE(contains(read_text(some), "comment colour sampled"));
  EXPECT_FALSE(contains(read_text(some), "comment note"));
}

// render-ply.sh: a PNG, a number at each contact, and axes that hold every vertex of the model,
// its arrows and its numbers (the rocker arm was cropped at the old zoom of 1.25).
TEST(Pictures3d, RenderPlyFramesTheWholeModelAndNumbersTheContacts) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  // The pawn: gnuplot takes about a minute over the rocker arm's 20,088 faces on a loaded machine.
  const Model model = load_model(dataset("pawn-312.off"));
  const std::vector<int> chosen{0, model.element_count() / 3, model.element_count() / 2, model.element_count() - 1};
  const std::string ply = write_picture(model, picture_of(model, chosen, {}));
  const std::string dir = temp_dir();
  const std::string script = dir + "/plot.gp", png = dir + "/picture.png";
  const std::string command = "RENDER_PLY_KEEP_SCRIPT='" + script + "' sh '" +
                              dataset("../reports/pictures/render-ply.sh") + "' '" + ply + "' '" + png + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_EQ(read_text(png).substr(1, 3), "PNG");
  const std::string text = read_text(script);
  EXPECT_TRUE(contains(text, "set view 70, 30, 1\n")) << text;
  for (std::size_t k = 1; k <= chosen.size(); ++k) {
    EXPECT_TRUE(contains(text, "set label " + std::to_string(k) + " \"" + std::to_string(k) + "\" at ")) << k;
  }
  const Mesh mesh = read_coloured_ply(ply);
  for (const char axis : {'x', 'y', 'z'}) {
    std::smatch match;
    ASSERT_TRUE(std::regex_search(text, match, std::regex(std::string("set ") + axis + "range \\[([^:]+):([^\\]]+)\\]")))
        << axis;
    const double low = std::stod(match[1]), high = std::stod(match[2]);
    const int i = axis - 'x';
    for (const auto v : mesh.vertices()) {
      ASSERT_GE(point(mesh, v)[i], low - 1e-6 * (high - low)) << axis;
      ASSERT_LE(point(mesh, v)[i], high + 1e-6 * (high - low)) << axis;
    }
  }
}
