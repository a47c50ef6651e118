#pragma once
// Where each cell's element-matrix entries sit in a sparse matrix's value array, found once
// per pattern, so that an assembly adds without a search per entry (the searches were half
// the time of a Navier–Stokes Jacobian). Entry (i, j) of cell c, for dofs d = dofs(c), is at
// of(c)[j * n + i]: −1 where d[i] or d[j] is negative or the entry is not needed.

#include "fem/csc_matrix.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace valvefsi::fem {

class CellMatrixPositions {
 public:
  // Finds the positions anew when J's pattern is not the one they were found for. dofs(c)
  // returns cell c's n unknowns in local order; needed(i, j) says whether the assembly adds
  // local entry (i, j), which must then be in the pattern (std::logic_error if not).
  template <class Dofs, class Needed>
  void update(const CscMatrix& J, int num_cells, int n, Dofs&& dofs, Needed&& needed) {
    if (pattern_ == J.pattern_id() && n_ == n && cells_ == num_cells) return;
    positions_.assign(std::size_t(num_cells) * n * n, -1);
    for (int c = 0; c < num_cells; ++c) {
      const auto d = dofs(c);
      int* p = positions_.data() + std::size_t(c) * n * n;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          if (d[i] >= 0 && d[j] >= 0 && needed(i, j)) p[j * n + i] = J.position(d[i], d[j]);
    }
    pattern_ = J.pattern_id(), n_ = n, cells_ = num_cells;
  }
  std::span<const int> of(int c) const { return {positions_.data() + std::size_t(c) * n_ * n_, std::size_t(n_ * n_)}; }

 private:
  std::vector<int> positions_;
  std::uint64_t pattern_ = 0;
  int n_ = 0, cells_ = 0;
};

}  // namespace valvefsi::fem
