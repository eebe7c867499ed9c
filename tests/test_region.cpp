// Regions (--region, --exclude-region; issue 22 item 6): their text, which elements each selects
// (checked against the geometry worked out here), the file's groups (OBJ g/usemtl, PLY face
// properties), and the front ends that take them from the declaration.
#include "test_support.h"

#include <api/requests.h>
#include <holdfast/case_settings.h>
#include <holdfast/mesh_io.h>
#include <holdfast/model_io.h>
#include <holdfast/region.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast {
namespace {

using nlohmann::json;
using namespace test;

std::string refusal(const std::string& text, const std::string& flag = "--region") {
  try {
    parse_regions(text, flag);
  } catch (const std::exception& error) {
    return error.what();
  }
  ADD_FAILURE() << text << " was taken";
  return {};
}

std::vector<int> selected(const Model& model, const std::string& regions, const std::string& excluded = "",
                          std::optional<std::vector<int>> candidates = std::nullopt) {
  return select_elements(model, candidates, regions.empty() ? std::vector<Region>{} : parse_regions(regions, "--region"),
                         excluded.empty() ? std::vector<Region>{} : parse_regions(excluded, "--exclude-region"));
}

// The elements whose outward normal is within `degrees` of `direction`, and those whose centre
// lies in [lo, hi], by plain loops over the model's triangles (their winding, not its normals).
std::vector<int> facing(const Model& model, const Eigen::Vector3d& direction, double degrees) {
  std::vector<int> ids;
  for (int e = 0; e < model.element_count(); ++e) {
    const auto& t = model.triangles()[e];
    const auto& v = model.vertices();
    Eigen::Vector3d outward = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    if (model.reversed()) outward = -outward;
    const double angle = std::acos(std::clamp(outward.dot(direction.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
    if (angle <= degrees + 1e-9) ids.push_back(e);
  }
  return ids;
}

TEST(RegionText, ReadsBackAsTyped) {
  const auto regions = parse_regions("normal:0,0,-1:30,box:0,0,0,1,1,0.5,group:lid", "--region");
  ASSERT_EQ(regions.size(), 3u);
  EXPECT_EQ(regions[0].kind, Region::Kind::normal);
  EXPECT_EQ(regions[0].numbers, std::vector<double>({0, 0, -1}));
  EXPECT_EQ(regions[0].degrees, 30.0);
  EXPECT_EQ(regions[1].kind, Region::Kind::box);
  EXPECT_EQ(regions[1].numbers.size(), 6u);
  EXPECT_EQ(regions[2].group, "lid");
  EXPECT_EQ(regions_text(regions), "normal:0,0,-1:30,box:0,0,0,1,1,0.5,group:lid");
  EXPECT_EQ(parse_regions("box:-1,-2,3,4", "--region")[0].numbers, std::vector<double>({-1, -2, 3, 4}));
}

TEST(RegionText, BadTextNamesTheFlagAndTheProblem) {
  EXPECT_TRUE(contains(refusal("cone:1,2,3"), "--region 'cone:1,2,3': expected normal:x,y,z:degrees"));
  EXPECT_TRUE(contains(refusal("normal:0,0,1"), "expected normal:x,y,z:degrees"));
  EXPECT_TRUE(contains(refusal("normal:0,0,0:10"), "nonzero"));
  EXPECT_TRUE(contains(refusal("normal:0,0,1:200"), "from 0 to 180"));
  EXPECT_TRUE(contains(refusal("normal:0,0,1,1:20"), "2 or 3 coordinates, found 4"));
  EXPECT_TRUE(contains(refusal("normal:0,x,1:20"), "--region"));
  EXPECT_TRUE(contains(refusal("box:0,0,0,1,1"), "4 (2D) or 6 (3D) coordinates, the low corner then the high one, found 5"));
  EXPECT_TRUE(contains(refusal("box:1,0,0,0,1,1"), "low corner comes first"));
  EXPECT_TRUE(contains(refusal("group:"), "expected group:NAME"));
  EXPECT_TRUE(contains(refusal("", "--exclude-region"), "--exclude-region"));
}

TEST(RegionSelection, NormalAndBoxAgainstTheGeometry) {
  const Model cube = load_model(test::dataset("cube.off"));  // [-1,1]^3, triangles 0-1 the base
  const Model pawn = load_model(test::dataset("pawn-312.off"));
  EXPECT_EQ(selected(cube, "normal:0,0,-1:30"), std::vector<int>({0, 1}));
  EXPECT_EQ(selected(cube, "normal:0,0,-1:30"), facing(cube, {0, 0, -1}, 30));
  // The four sides: within 90 degrees of -z but the base excluded, or within 1 degree of the plane.
  EXPECT_EQ(selected(cube, "normal:1,0,0:1,normal:-1,0,0:1,normal:0,1,0:1,normal:0,-1,0:1"),
            std::vector<int>({4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(selected(cube, "", "normal:0,0,1:10,normal:0,0,-1:10"), std::vector<int>({4, 5, 6, 7, 8, 9, 10, 11}));
  for (const double degrees : {5.0, 30.0, 60.0, 95.0}) {
    EXPECT_EQ(selected(pawn, "normal:0,0.3,-1:" + std::to_string(degrees)), facing(pawn, {0, 0.3, -1}, degrees))
        << degrees;
  }
  // Box: the centre inside, by a loop here.
  std::vector<int> low;
  for (int e = 0; e < pawn.element_count(); ++e) {
    if (pawn.centre(e).z() <= 0.2 && pawn.centre(e).x() >= -0.1) low.push_back(e);
  }
  ASSERT_FALSE(low.empty());
  EXPECT_EQ(selected(pawn, "box:-0.1,-10,-10,10,10,0.2"), low);
  // The union of two regions, minus an excluded one, within the candidates (in their order).
  // (The base's centres lie at x = 1/3 and -1/3, the +x side's at x = 1.)
  EXPECT_EQ(selected(cube, "normal:0,0,-1:5,normal:1,0,0:5", "box:0.5,-1,-1,1,1,1"), std::vector<int>({0, 1}));
  EXPECT_EQ(selected(cube, "normal:0,0,-1:5,normal:1,0,0:5", "box:0,-1,-1,1,1,1"), std::vector<int>({1}));
  EXPECT_EQ(selected(cube, "normal:1,0,0:5,normal:0,0,-1:5", "", std::vector<int>{7, 0, 3, 6}), std::vector<int>({7, 0, 6}));
  // 2D: the square's bottom side faces -y; a box around its right side.
  const Model square = load_model(test::dataset("square.xy"));
  EXPECT_EQ(selected(square, "normal:0,-1:10"), std::vector<int>({0}));
  EXPECT_EQ(selected(square, "box:0.9,0.1,1.1,0.9"), std::vector<int>({1}));
}

// The selection of `settings` on `model` is refused (std::invalid_argument) saying `says`.
void expect_selection_refused(const CaseSettings& settings, const Model& model, const std::string& says) {
  try {
    settings.selection(model);
    ADD_FAILURE() << "a selection was taken that should be refused with: " << says;
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(contains(error.what(), says)) << error.what();
  }
}

TEST(RegionSelection, ChecksAgainstTheModel) {
  CaseSettings settings;
  settings.regions = parse_regions("normal:0,1:10", "--region");
  const Model cube = load_model(test::dataset("cube.off"));
  expect_selection_refused(settings, cube, "--region 'normal:0,1:10': a 3D model takes normal:x,y,z:degrees");
  // An empty selection.
  settings.regions = parse_regions("normal:0,0,1:10", "--region");
  settings.excluded_regions = parse_regions("box:-2,-2,0.5,2,2,2", "--exclude-region");
  expect_selection_refused(settings, cube, "selects no element");
  // A group of a file without groups.
  settings.excluded_regions.reset();
  settings.regions = parse_regions("group:lid", "--region");
  expect_selection_refused(settings, cube, "has no groups");
}

const char* const kGroupedObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "g base\nusemtl steel\nf 1 3 2\nf 1 4 3\n"
    "g lid top\nf 5 6 7\nf 5 7 8\n"
    "g sides\nusemtl rubber\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8 7\nf 4 1 5\nf 4 5 8\n";

TEST(RegionGroups, ObjGroupsAndMaterialsArePerFace) {
  const std::string path = test::temp_dir() + "/grouped.obj";
  test::write_text(path, kGroupedObj);
  const Model model = load_model(path);
  ASSERT_EQ(model.element_count(), 12);  // the quad 3 4 8 7 splits into two triangles
  EXPECT_EQ(model.groups().names, std::vector<std::string>({"base", "steel", "lid", "top", "sides", "rubber"}));
  EXPECT_EQ(selected(model, "group:base"), std::vector<int>({0, 1}));
  EXPECT_EQ(selected(model, "group:top"), std::vector<int>({2, 3}));
  EXPECT_EQ(selected(model, "group:steel"), std::vector<int>({0, 1, 2, 3}));  // usemtl carries on past `g`
  EXPECT_EQ(selected(model, "group:rubber"), std::vector<int>({4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(selected(model, "group:sides", "group:steel"), selected(model, "group:rubber"));
  // Refinement: each child keeps its element's groups.
  const Model finer = refine(model, 1);
  EXPECT_EQ(selected(finer, "group:lid"), std::vector<int>({8, 9, 10, 11, 12, 13, 14, 15}));
  CaseSettings settings;
  settings.regions = parse_regions("group:handle", "--region");
  try {
    settings.selection(model);
    ADD_FAILURE() << "an unknown group was taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(contains(error.what(), "no group 'handle'")) << error.what();
    EXPECT_TRUE(contains(error.what(), "base, steel, lid, top, sides and rubber")) << error.what();
  }
  // A file without groups keeps none.
  EXPECT_TRUE(read_mesh_file(test::dataset("cube.off")).groups.names.empty());
}

TEST(RegionGroups, PlyIntegerFacePropertiesAreGroups) {
  const std::string path = test::temp_dir() + "/parts.ply";
  test::write_text(path,
                   "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 4\nproperty list uchar int vertex_indices\nproperty uchar part\nproperty float weight\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                   "3 0 2 1 7 0.5\n3 0 1 3 7 0.5\n3 1 2 3 2 0.5\n3 0 3 2 7 0.25\n");
  const Model model = load_model(path);
  EXPECT_EQ(model.groups().names, std::vector<std::string>({"part=7", "part=2"}));  // not the float
  EXPECT_EQ(selected(model, "group:part=7"), std::vector<int>({0, 1, 3}));
  EXPECT_EQ(selected(model, "group:part=2"), std::vector<int>({2}));
}

TEST(RegionFrontEnds, CommandLineRepeatsAndIntersectsWithCandidates) {
  const std::string pawn = test::dataset("pawn-312.off");
  const Model model = load_model(pawn);
  const std::vector<int> union_of = selected(model, "normal:0,0,-1:40,box:-10,-10,0.5,10,10,10");
  const test::CliRun run = run_cli({"search", pawn, "--points", "4", "--max-visited", "5", "--json", "--region",
                                    "normal:0,0,-1:40", "--region", "box:-10,-10,0.5,10,10,10"});
  ASSERT_EQ(run.status, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_EQ(result.at("candidates").get<std::vector<int>>(), union_of);
  // The result names the regions as typed (the search can be run again from it), not only their ids.
  EXPECT_EQ(result.at("region"), "normal:0,0,-1:40,box:-10,-10,0.5,10,10,10");
  EXPECT_EQ(result.at("exclude_region"), "none");
  for (int e : result.at("elements").get<std::vector<int>>()) {
    EXPECT_TRUE(std::find(union_of.begin(), union_of.end(), e) != union_of.end()) << e;
  }
  // With --candidates: those of both; --exclude-region takes away.
  const test::CliRun both = run_cli({"search", pawn, "--points", "3", "--max-visited", "5", "--json", "--candidates",
                                     "0,30,60,90,120,150,180,210,240,270,300", "--exclude-region", "normal:0,0,-1:60"});
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_EQ(json::parse(both.out).at("candidates").get<std::vector<int>>(),
            selected(model, "", "normal:0,0,-1:60", std::vector<int>{0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300}));
  // info counts the selection.
  const test::CliRun info = run_cli({"info", pawn, "--json", "--region", "normal:0,0,-1:40", "--region",
                                     "box:-10,-10,0.5,10,10,10"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out).at("selected"), union_of.size());
  const test::CliRun text = run_cli({"info", pawn, "--exclude-region", "normal:0,0,-1:40"});
  EXPECT_TRUE(contains(text.out, "selected        " +
                                     std::to_string(selected(model, "", "normal:0,0,-1:40").size()) + " of 312 elements"))
      << text.out;
  // Bad text, and a region that does not suit the model: one line naming the flag.
  expect_usage_error({"search", pawn, "--points", "4", "--region", "normal:0,0,1"}, {"--region", "normal:x,y,z:degrees"});
  expect_usage_error({"search", pawn, "--points", "4", "--exclude-region", "box:0,0,1,1"},
                     {"--exclude-region", "a 3D model takes box:x0,y0,z0,x1,y1,z1"});
  expect_usage_error({"info", pawn, "--region", "group:lid"}, {"--region", "has no groups"});
  // The help states which normal a region means.
  const test::CliRun help = run_cli({"search", "--help"});
  EXPECT_TRUE(contains(help.out, "the element's outward")) << help.out;
}

TEST(RegionFrontEnds, LibraryRequestAndSolversListing) {
  const std::string pawn = test::dataset("pawn-312.off");
  const json result = api::search(api::load_model_source(pawn),
                                  {{"points", "4"}, {"max-visited", "5"}, {"region", "normal:0,0,-1:40,box:-10,-10,0.5,10,10,10"}});
  EXPECT_EQ(result.at("candidates").get<std::vector<int>>(),
            selected(load_model(pawn), "normal:0,0,-1:40,box:-10,-10,0.5,10,10,10"));
  std::vector<std::string> names;
  const json listing = api::solvers();
  for (const auto& setting : listing.at("case_settings")) names.push_back(setting.at("name"));
  for (const char* name : {"allow-open", "flip-normals", "region", "exclude-region"}) {
    EXPECT_TRUE(std::find(names.begin(), names.end(), name) != names.end()) << name;
  }
}

}  // namespace
}  // namespace holdfast
