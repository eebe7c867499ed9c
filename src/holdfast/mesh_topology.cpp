#include "holdfast/mesh_topology.h"

#include "holdfast/mesh_io.h"

#include <algorithm>

namespace holdfast {

std::vector<EdgeUse> sorted_edge_uses(const std::vector<std::array<int, 3>>& triangles) {
  const int nt = static_cast<int>(triangles.size());
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      uses.push_back({edge_key(std::min(a, b), std::max(a, b)), t, a < b});
    }
  }
  std::sort(uses.begin(), uses.end());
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
