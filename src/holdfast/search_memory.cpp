#include "holdfast/search_memory.h"

#include <Eigen/Core>

namespace holdfast {

SearchMemory search_memory(const Model& model, int cone_edges, int starts) {
  using u64 = std::uint64_t;
  const u64 n = static_cast<u64>(model.element_count());
  const u64 wrench_dimension = model.dimension() == 2 ? 3 : 6;
  const u64 edges = model.dimension() == 2 ? 2 : static_cast<u64>(cone_edges);
  const auto adjacency_bytes = [](const Adjacency& a) {
    return (a.offsets.size() + a.neighbors.size()) * sizeof(int);
  };
  const Adjacency& extended = model.adjacency(Neighborhood::extended);

  SearchMemory memory;
  memory.cone_edges = static_cast<int>(edges);
  memory.starts = starts;
  memory.model = model.vertices().size() * sizeof(Eigen::Vector3d) + model.triangles().size() * 3 * sizeof(int) +
                 n * (2 * sizeof(Eigen::Vector3d) + sizeof(double)) + adjacency_bytes(extended) +
                 adjacency_bytes(model.adjacency(Neighborhood::standard)) + model.groups().of_element.size() * sizeof(int);
  // Eigen matrices of doubles: one column per cone edge, and one per contact's normal.
  memory.wrenches = wrench_dimension * n * (edges + 1) * sizeof(double);
  // A copy of the adjacency, and a double per neighbour for its step's cost.
  memory.graph = adjacency_bytes(extended) + extended.neighbors.size() * sizeof(double);
  // Per start: a max tree over the candidates (twice the next power of two of them, doubles),
  // the distances by element, the candidates, their leaves and the elements an update lowered.
  u64 leaves = 1;
  while (leaves < n) leaves *= 2;
  memory.sequences = static_cast<u64>(starts) * (2 * leaves * sizeof(double) + n * (sizeof(double) + 3 * sizeof(int)));
  return memory;
}

}  // namespace holdfast
