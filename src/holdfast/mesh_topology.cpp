#include "holdfast/mesh_topology.h"

#include "holdfast/mesh_io.h"

#include <algorithm>

namespace holdfast {

std::vector<EdgeUse> sorted_edge_uses(const std::vector<std::array<int, 3>>& triangles) {
  const int nt = static_cast<int>(triangles.size());
  const std::size_t count = 3 * static_cast<std::size_t>(nt);
  int top = -1;
  for (const auto& tri : triangles) top = std::max({top, tri[0], tri[1], tri[2]});
  const auto use = [&triangles](int t, int k) {
    const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
    return EdgeUse{edge_key(std::min(a, b), std::max(a, b)), t, a < b};
  };
  std::vector<EdgeUse> uses;
  if (static_cast<std::size_t>(top) > 4 * count + 1024) {  // ids far beyond the mesh: no buckets for them
    uses.reserve(count);
    for (int t = 0; t < nt; ++t) {
      for (int k = 0; k < 3; ++k) uses.push_back(use(t, k));
    }
    std::sort(uses.begin(), uses.end());
    return uses;
  }
  // A counting sort by the lower vertex (stable: triangles stay ascending), then each lower
  // vertex's few uses sorted: std::sort's order (keys and triangles are unique pairs) in linear
  // time, where sorting the whole was a tenth of loading a million triangles.
  std::vector<std::size_t> end(static_cast<std::size_t>(top) + 2, 0);
  for (const auto& tri : triangles) {
    for (int k = 0; k < 3; ++k) ++end[std::min(tri[k], tri[(k + 1) % 3]) + 1];
  }
  for (std::size_t v = 1; v < end.size(); ++v) end[v] += end[v - 1];
  uses.resize(count);
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const EdgeUse edge = use(t, k);
      uses[end[edge.lower()]++] = edge;  // end[v] moves from the start of v's uses to their end
    }
  }
  std::size_t first = 0;
  for (std::size_t v = 0; v + 1 < end.size(); ++v) {
    std::sort(uses.begin() + first, uses.begin() + end[v]);
    first = end[v];
  }
  return uses;
}

SurfaceDefects surface_defects(const RawMesh& mesh) {
  const std::vector<EdgeUse> uses = sorted_edge_uses(mesh.triangles);
  SurfaceDefects defects;
  int first_triangle = -1;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i != 2) {
      (j - i == 1 ? defects.boundary_edges : defects.nonmanifold_edges) += 1;
      if (first_triangle < 0 || uses[i].triangle < first_triangle) {
        first_triangle = uses[i].triangle;
        defects.first_edge = {uses[i].lower(), uses[i].upper()};
      }
    }
    i = j;
  }
  if (first_triangle >= 0 && static_cast<std::size_t>(first_triangle) < mesh.triangle_lines.size()) {
    defects.first_edge_line = mesh.triangle_lines[first_triangle];
  }
  return defects;
}

}  // namespace holdfast
