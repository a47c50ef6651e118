#pragma once
// A square sparse matrix in compressed-column form (UMFPACK's native layout) whose
// pattern is fixed when it is built, so values can be re-assembled into it every Newton
// iteration and the factorization's symbolic analysis reused while the pattern lasts.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace valvefsi::fem {

class CscMatrix {
 public:
  CscMatrix() = default;
  // Pattern from groups of mutually coupled unknowns (one group per cell: every pair of
  // its dofs gets an entry), single (row, col) entries (a body unknown's dense column),
  // and the diagonal.
  static CscMatrix from_couplings(int n, const std::vector<std::vector<int>>& groups,
                                  const std::vector<std::pair<int, int>>& entries = {});

  int size() const { return n_; }
  std::int64_t nonzeros() const { return static_cast<std::int64_t>(row_.size()); }
  // Identity of the pattern: changes whenever a matrix with a new pattern is built.
  std::uint64_t pattern_id() const { return pattern_id_; }

  void set_zero() { std::fill(val_.begin(), val_.end(), 0.0); }
  // Position of (row, col) in the value array; the entry must be in the pattern.
  int position(int row, int col) const;
  void add(int row, int col, double v) { val_[position(row, col)] += v; }
  // Adds a dense block K(i,j) at (dofs[i], dofs[j]); dofs < 0 are skipped.
  template <class Block>
  void add_block(std::span<const int> dofs, const Block& K) {
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      if (dofs[j] < 0) continue;
      for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i] >= 0) add(dofs[i], dofs[j], K(i, j));
    }
  }
  // Replaces row r by the identity row (Dirichlet condition on unknown r).
  void set_identity_row(int r);
  // Column c's entries: values (writable) and their row indices.
  std::span<double> column_values(int c) { return {val_.data() + col_[c], val_.data() + col_[c + 1]}; }
  std::span<const int> column_rows(int c) const { return {row_.data() + col_[c], row_.data() + col_[c + 1]}; }
  // Calls f(col, value) for every entry of row r.
  template <class F>
  void for_each_in_row(int r, F&& f) const {
    for (int k = rowptr_[r]; k < rowptr_[r + 1]; ++k) f(rowcol_[k], val_[rowpos_[k]]);
  }

  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;

  const std::vector<int>& colptr() const { return col_; }
  const std::vector<int>& rowind() const { return row_; }
  const std::vector<double>& values() const { return val_; }
  std::vector<double>& values() { return val_; }

 private:
  int n_ = 0;
  std::vector<int> col_, row_;
  std::vector<double> val_;
  // Row-wise index of the entries, for set_identity_row: entries of row r are at
  // rowpos_[rowptr_[r] .. rowptr_[r+1]).
  std::vector<int> rowptr_, rowpos_, rowcol_;
  std::uint64_t pattern_id_ = 0;
};

}  // namespace valvefsi::fem
