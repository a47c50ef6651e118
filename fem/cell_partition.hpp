#pragma once
// Element loops on several threads whose sums are the same to the last bit as on one thread.
// Each node (and so each row of the matrix and of the residual) has one owning thread; a
// thread visits, in ascending order, every cell that has a node it owns, and adds only the
// rows it owns. Every entry then receives its cells' contributions in ascending cell order,
// whatever the number of threads: the order of the one-thread loop. The price is that a cell
// on the border between two threads' nodes is integrated by both; the cells are split
// into slabs along x or y, whichever crosses fewer cells, so that border stays thin. There
// are no locks, no barriers and no per-thread copies of the matrix.

#include "fem/threads.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <exception>
#include <memory>
#include <span>
#include <vector>

namespace valvefsi::fem {

class CellPartition {
 public:
  // `parts` ≥ 1 slabs of the cells by their centroids (the node coordinates at this moment:
  // later mesh motion changes only the balance, never the sums), along x or y, in 2D or 3D.
  template <std::size_t K, int D>
  CellPartition(const std::vector<std::array<int, K>>& cells, const std::vector<Eigen::Matrix<double, D, 1>>& nodes,
                int parts);

  int parts() const { return static_cast<int>(cells_.size()); }
  // Part t's cells, ascending, and for each the bit mask of its nodes (bit a: the cell's node a)
  // that part t owns.
  std::span<const int> cells(int t) const { return cells_[t]; }
  std::span<const std::uint32_t> owned(int t) const { return owned_[t]; }
  // Cells integrated by more than one part.
  int shared_cells() const { return shared_; }

 private:
  void build(const std::vector<int>& cell_nodes, int nodes_per_cell, const std::vector<Eigen::Vector2d>& centroids,
             int num_nodes, int parts);
  std::vector<std::vector<int>> cells_;
  std::vector<std::vector<std::uint32_t>> owned_;
  int shared_ = 0;
};

// Below this many cells per thread a loop runs on fewer threads: handing a thread its part
// would cost more than it saves.
inline constexpr int kMinCellsPerThread = 200;

// The partition of one mesh's cells for the loops of its assembly: for thread_count()
// threads (fewer on a small mesh), made when first asked for with that many and kept. Not
// for concurrent callers: one assembly at a time.
template <std::size_t K, int D = 2>
class CellPartitionCache {
 public:
  CellPartitionCache(const std::vector<std::array<int, K>>& cells, const std::vector<Eigen::Matrix<double, D, 1>>& nodes)
      : cells_(&cells), nodes_(&nodes) {}
  const CellPartition& get() const {
    const int n = static_cast<int>(cells_->size());
    const int parts = std::max(1, std::min(thread_count(), n / kMinCellsPerThread));
    if (!partition_ || partition_->parts() != parts)
      partition_ = std::make_shared<const CellPartition>(*cells_, *nodes_, parts);
    return *partition_;
  }

 private:
  const std::vector<std::array<int, K>>* cells_;
  const std::vector<Eigen::Matrix<double, D, 1>>* nodes_;
  mutable std::shared_ptr<const CellPartition> partition_;
};

// Runs body(state, c, owned) for every cell c of every part, part t on thread t, each thread
// with its own state from make_state() (its quadrature buffers); body adds the rows of the
// nodes in `owned` only. An exception is rethrown after the loop: the one of the lowest cell
// that threw, as on one thread.
template <class MakeState, class Body>
void for_each_owned_cell(const CellPartition& partition, MakeState&& make_state, Body&& body) {
  const int parts = partition.parts();
  std::vector<std::exception_ptr> error(parts);
  std::vector<int> failed_cell(parts, INT_MAX);
  const auto work = [&](int t) {
    const auto cells = partition.cells(t);
    const auto owned = partition.owned(t);
    std::size_t i = 0;
    try {
      auto state = make_state();
      for (; i < cells.size(); ++i) body(state, cells[i], owned[i]);
    } catch (...) {
      error[t] = std::current_exception();
      failed_cell[t] = i < cells.size() ? cells[i] : -1;
    }
  };
  run_parts(parts, work);
  int first = 0;
  for (int t = 1; t < parts; ++t)
    if (failed_cell[t] < failed_cell[first]) first = t;
  if (error[first]) std::rethrow_exception(error[first]);
}

// The cell node of each local unknown of a Taylor–Hood cell: velocity D·a + i at node a, then
// pressure D·NU + b at vertex b.
template <int D, int NU, int NP>
constexpr std::array<int, D * NU + NP> taylor_hood_node_of() {
  std::array<int, D * NU + NP> n{};
  for (int k = 0; k < D * NU + NP; ++k) n[k] = k < D * NU ? k / D : k - D * NU;
  return n;
}

// A cell's residual Fe and, with values != nullptr, its matrix Ke (the entries `needed`, at
// `positions`, column-major) added to the rows of the unknowns whose node the part owns: what
// each body of for_each_owned_cell does with its cell, so that every entry receives the same
// sums in the same order on any number of threads.
template <std::size_t N, class Fe, class Ke, class Needed>
void add_owned_rows(const std::array<int, N>& node_of, std::uint32_t owned, const std::array<int, N>& dofs,
                    const Fe& fe, const Ke& ke, std::span<const int> positions, Eigen::VectorXd& F, double* values,
                    Needed&& needed) {
  constexpr int n = static_cast<int>(N);
  for (int k = 0; k < n; ++k)
    if (owned >> node_of[k] & 1u) F[dofs[k]] += fe[k];
  if (!values) return;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (needed(i, j) && owned >> node_of[i] & 1u) values[positions[j * n + i]] += ke(i, j);
}

template <std::size_t K, int D>
CellPartition::CellPartition(const std::vector<std::array<int, K>>& cells,
                             const std::vector<Eigen::Matrix<double, D, 1>>& nodes, int parts) {
  std::vector<int> cell_nodes;
  std::vector<Eigen::Vector2d> centroids;  // their x and y: the slabs' axes
  cell_nodes.reserve(cells.size() * K);
  centroids.reserve(cells.size());
  for (const auto& cell : cells) {
    Eigen::Matrix<double, D, 1> x = Eigen::Matrix<double, D, 1>::Zero();
    for (int node : cell) cell_nodes.push_back(node), x += nodes[node];
    centroids.push_back(x.template head<2>() / double(K));
  }
  build(cell_nodes, static_cast<int>(K), centroids, static_cast<int>(nodes.size()), parts);
}

}  // namespace valvefsi::fem
