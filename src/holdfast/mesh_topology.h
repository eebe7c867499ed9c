// How the triangles of a mesh use its edges: the one sort of edge uses that both the model's
// checks (closed, consistently oriented, model.cpp) and `info`'s report of an open mesh
// (surface_defects) rest on.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace holdfast {

struct RawMesh;

// An undirected edge as one 64-bit key: `from` in the high half, `to` in the low half (so keys
// order as the pairs (from, to) do).
inline std::uint64_t edge_key(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) | static_cast<std::uint32_t>(to);
}

// One side of one triangle.
struct EdgeUse {
  std::uint64_t key;  // the undirected edge, edge_key(lower vertex id, higher vertex id)
  int triangle;
  bool forward;  // traversed from the lower vertex id to the higher
  int lower() const { return static_cast<int>(key >> 32); }
  int upper() const { return static_cast<int>(key & 0xffffffffu); }
  bool operator<(const EdgeUse& other) const { return key != other.key ? key < other.key : triangle < other.triangle; }
};

// The three edge uses of every triangle (vertex ids not negative), sorted by edge and then by
// triangle: the uses of one edge are adjacent. Sorting (rather than hashing) keeps this fast on
// meshes of millions of triangles.
std::vector<EdgeUse> sorted_edge_uses(const std::vector<std::array<int, 3>>& triangles);

// Where a mesh as read fails to be closed: edges used by one triangle (boundary) or by more than
// two (non-manifold), and the first such edge in file order, for `info` to report.
struct SurfaceDefects {
  long boundary_edges = 0;
  long nonmanifold_edges = 0;
  std::array<int, 2> first_edge{-1, -1};  // its vertices
  long first_edge_line = 0;               // the file line of a triangle using it (0: none known)
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
};
// The mesh's vertex ids must lie within its vertices.
SurfaceDefects surface_defects(const RawMesh& mesh);

}  // namespace holdfast
