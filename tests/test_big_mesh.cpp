// Loading at scale (issue 20, item 2): the linear-time edge-use order against a plain sort, the
// readers' reused field splits against fresh ones, STL corners merged as exactly equal values,
// and the search memory estimate against the structures it counts.
#include "test_support.h"

#include <holdfast/mesh_io.h>
#include <holdfast/mesh_topology.h>
#include <holdfast/model.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>
#include <holdfast/search_memory.h>
#include <holdfast/text_parsing.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace holdfast;
using namespace holdfast::test;

namespace {

// The order sorted_edge_uses had: every use, sorted whole by (edge, triangle).
std::vector<EdgeUse> sorted_whole(const std::vector<std::array<int, 3>>& triangles) {
  std::vector<EdgeUse> uses;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      uses.push_back({edge_key(std::min(a, b), std::max(a, b)), t, a < b});
    }
  }
  std::sort(uses.begin(), uses.end());
  return uses;
}

void expect_same_uses(const std::vector<std::array<int, 3>>& triangles, const std::string& what) {
  const std::vector<EdgeUse> expected = sorted_whole(triangles), got = sorted_edge_uses(triangles);
  ASSERT_EQ(got.size(), expected.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].key, expected[i].key) << what << ", use " << i;
    ASSERT_EQ(got[i].triangle, expected[i].triangle) << what << ", use " << i;
    ASSERT_EQ(got[i].forward, expected[i].forward) << what << ", use " << i;
  }
}

}  // namespace

TEST(BigMesh, EdgeUsesInTheOrderOfAWholeSort) {
  for (const char* name : {"tetrahedron.off", "cube.off", "octahedron.off", "dodecahedron-960.off", "pawn-1248.off"}) {
    expect_same_uses(load_model(dataset(name)).triangles(), name);
  }
  expect_same_uses(refine(load_model(dataset("pawn-312.off")), 2).triangles(), "pawn-312 refined twice");
  const std::string rocker = shared_mesh("rocker-arm.obj");
  if (!rocker.empty()) expect_same_uses(load_model(rocker).triangles(), "rocker arm");

  // Open, non-manifold and shuffled triangle soups (distinct vertices per triangle, as the
  // callers guarantee), with ids both dense and far beyond the triangle count (the plain sort).
  Rng rng(7);
  for (const int top : {5, 40, 1000, 2000000000}) {
    std::vector<std::array<int, 3>> soup;
    for (int t = 0; t < 300; ++t) {
      std::array<int, 3> tri{};
      do {
        for (int& v : tri) v = static_cast<int>(rng.below(static_cast<std::uint64_t>(top)));
      } while (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]);
      soup.push_back(tri);
    }
    expect_same_uses(soup, "soup of ids below " + std::to_string(top));
  }
  EXPECT_TRUE(sorted_edge_uses({}).empty());
}

TEST(BigMesh, ReusedFieldSplitsMatchFreshOnes) {
  const std::vector<std::string> lines = {"v 1 2 3",  "  3 10 20 30  ", "f 1/2/3 4//5 6", "", "   ",
                                          "a,b, c",   "\tx\ty\r",        "one",            "3 0 1 2",
                                          "1,,2 ,3"};
  for (const bool commas : {false, true}) {
    std::vector<std::string> reused;
    for (int pass = 0; pass < 2; ++pass) {
      for (const auto& line : lines) {
        split_fields(line, reused, commas);
        EXPECT_EQ(reused, split_fields(line, commas)) << "'" << line << "', commas " << commas;
      }
    }
  }
  EXPECT_EQ(split_fields("  a  bb\tccc ", false), (std::vector<std::string>{"a", "bb", "ccc"}));
  EXPECT_EQ(split_fields("1,2, 3", true), (std::vector<std::string>{"1", "2", "3"}));
}

// A tetrahedron whose apex is written once as 0 and once as -0: one vertex, as std::map's
// ordering made it (neither is less than the other), in both STL encodings.
TEST(BigMesh, StlCornersEqualAsNumbersAreOneVertex) {
  const std::array<std::array<float, 3>, 4> p = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const std::array<std::array<int, 3>, 4> faces = {{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  const auto corner = [&](int face, int k) {
    std::array<float, 3> c = p[faces[face][k]];
    if (face == 1 && faces[face][k] == 0) c = {-0.0f, -0.0f, -0.0f};  // the same point, signed zeros
    return c;
  };
  std::string text = "solid t\n";
  std::string binary(80, ' ');
  const std::uint32_t count = 4;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  for (int f = 0; f < 4; ++f) {
    text += "facet normal 0 0 0\nouter loop\n";
    const float zero[3] = {0, 0, 0};
    binary.append(reinterpret_cast<const char*>(zero), sizeof zero);
    for (int k = 0; k < 3; ++k) {
      const auto c = corner(f, k);
      text += "vertex " + std::string(std::signbit(c[0]) ? "-0" : format_number(c[0])) + " " +
              (std::signbit(c[1]) ? "-0" : format_number(c[1])) + " " +
              (std::signbit(c[2]) ? "-0" : format_number(c[2])) + "\n";
      binary.append(reinterpret_cast<const char*>(c.data()), 12);
    }
    text += "endloop\nendfacet\n";
    binary.append(2, '\0');
  }
  text += "endsolid t\n";
  const std::string dir = temp_dir();
  write_text(dir + "/signed-zero.stl", text);
  write_text(dir + "/signed-zero-binary.stl", binary);
  for (const char* name : {"/signed-zero.stl", "/signed-zero-binary.stl"}) {
    const RawMesh mesh = read_mesh_file(dir + name);
    EXPECT_EQ(mesh.vertices.size(), 4u) << name;
    ASSERT_EQ(mesh.triangles.size(), 4u) << name;
    EXPECT_EQ(mesh.triangles[1][0], 0) << name;  // the -0 apex is vertex 0, met first as +0
    EXPECT_NO_THROW(load_model(dir + name)) << name;  // closed: the two zeros are one vertex
  }
}

// Each part against the sizes of what a search builds, counted independently.
TEST(BigMesh, SearchMemoryCountsTheStructuresItNames) {
  const auto model = shared_dataset("pawn-1248.off");
  const int n = model->element_count();
  for (const int k : {4, 8}) {
    const SearchMemory memory = search_memory(*model, k);
    const Problem problem(model, test::contact_settings(0.2, k), 7);
    const auto& table = problem.wrenches();
    EXPECT_EQ(memory.wrenches, sizeof(double) * static_cast<std::uint64_t>(table.wrenches().size() +
                                                                          table.normal_wrench_directions().size()))
        << k;
    EXPECT_EQ(memory.cone_edges, k);
    EXPECT_EQ(memory.starts, 3);
    std::uint64_t model_bytes = 24ull * model->vertex_count() + 12ull * n + 56ull * n;
    std::uint64_t neighbours = 0;
    for (const auto which : {Neighborhood::standard, Neighborhood::extended}) {
      const Adjacency& a = model->adjacency(which);
      model_bytes += 4ull * (a.offsets.size() + a.neighbors.size());
      if (which == Neighborhood::extended) neighbours = a.neighbors.size();
    }
    EXPECT_EQ(memory.model, model_bytes);
    EXPECT_EQ(memory.graph, 4ull * (n + 1) + 12ull * neighbours);
    // 1,248 candidates: a tree of 2 x 2048 leaves' nodes per start.
    EXPECT_EQ(memory.sequences, 3ull * (2 * 2048 * 8 + 20ull * n));
    EXPECT_EQ(memory.total(), SearchMemory::kProgram + memory.model + memory.wrenches + memory.graph + memory.sequences);
  }
  // 2D: a cone of two edges in a 3D wrench space, whatever the cone edges say.
  const auto square = shared_dataset("square.xy");
  const Problem flat(square, test::contact_settings(0.2), 3);
  EXPECT_EQ(search_memory(*square, 8).wrenches,
            sizeof(double) * static_cast<std::uint64_t>(flat.wrenches().wrenches().size() +
                                                        flat.wrenches().normal_wrench_directions().size()));
  EXPECT_EQ(search_memory(*square, 8).cone_edges, 2);
}
