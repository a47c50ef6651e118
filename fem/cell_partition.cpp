#include "fem/cell_partition.hpp"

#include <algorithm>
#include <numeric>

namespace valvefsi::fem {
namespace {

// The part of every cell: `parts` slabs of equal cell counts along axis `axis`.
std::vector<int> slabs(const std::vector<Eigen::Vector2d>& centroids, int axis, int parts) {
  const int n = static_cast<int>(centroids.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  std::vector<int> part(n);
  for (int k = 0; k < n; ++k) part[order[k]] = static_cast<int>(static_cast<long>(k) * parts / n);
  return part;
}

}  // namespace

void CellPartition::build(const std::vector<int>& cell_nodes, int nodes_per_cell,
                          const std::vector<Eigen::Vector2d>& centroids, int num_nodes, int parts) {
  const int n = static_cast<int>(centroids.size());
  parts = std::max(1, parts);
  // A node belongs to the part of the lowest cell that has it; a part visits every cell with
  // a node of its own.
  const auto lists = [&](const std::vector<int>& part, std::vector<std::vector<int>>& cells,
                         std::vector<std::vector<std::uint32_t>>& owned) {
    std::vector<int> owner(num_nodes, -1);
    for (int c = 0; c < n; ++c)
      for (int a = 0; a < nodes_per_cell; ++a) {
        int& o = owner[cell_nodes[c * nodes_per_cell + a]];
        if (o < 0) o = part[c];
      }
    cells.assign(parts, {});
    owned.assign(parts, {});
    int shared = 0;
    for (int c = 0; c < n; ++c) {
      int visits = 0;
      for (int t = 0; t < parts; ++t) {
        std::uint32_t mask = 0;
        for (int a = 0; a < nodes_per_cell; ++a)
          if (owner[cell_nodes[c * nodes_per_cell + a]] == t) mask |= 1u << a;
        if (mask) cells[t].push_back(c), owned[t].push_back(mask), ++visits;
      }
      shared += visits > 1;
    }
    return shared;
  };
  shared_ = lists(slabs(centroids, 0, parts), cells_, owned_);
  if (parts == 1) return;
  std::vector<std::vector<int>> cells_y;
  std::vector<std::vector<std::uint32_t>> owned_y;
  const int shared_y = lists(slabs(centroids, 1, parts), cells_y, owned_y);
  if (shared_y < shared_) cells_.swap(cells_y), owned_.swap(owned_y), shared_ = shared_y;
}

}  // namespace valvefsi::fem
