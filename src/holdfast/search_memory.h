// What a search will hold in memory, estimated before it runs (`info` reports it): the parts
// that grow with the model, counted from the sizes of the structures a swap search builds.
#pragma once

#include "holdfast/model.h"

#include <cstdint>

namespace holdfast {

struct SearchMemory {
  int cone_edges = 0;          // per contact (3D); 2D cones have two edges
  int starts = 0;              // walks, each with its own farthest-point sequence
  std::uint64_t model = 0;     // vertices, triangles, centres, normals, sizes, both adjacencies
  std::uint64_t wrenches = 0;  // the wrench table: every cone edge's wrench, and each normal's
  std::uint64_t graph = 0;     // the element graph of the walks (extended neighbours, step costs)
  std::uint64_t sequences = 0; // the starts' farthest-point trees and distances
  // A fixed allowance for the program and its libraries (a search on the square peaks at 16 MiB).
  static constexpr std::uint64_t kProgram = 24ull << 20;
  std::uint64_t total() const { return kProgram + model + wrenches + graph + sequences; }
};

// For a swap search on `model` (as loaded, refined if it is) with `cone_edges` edges per cone and
// `starts` walks, every element a candidate, mu above 0.
SearchMemory search_memory(const Model& model, int cone_edges, int starts = 3);

}  // namespace holdfast
