#include "fem/csc_matrix.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

namespace valvefsi::fem {

CscMatrix CscMatrix::from_couplings(int n, const std::vector<std::vector<int>>& groups,
                                    const std::vector<std::pair<int, int>>& entries) {
  // Column lists first, then sort and deduplicate each column.
  std::vector<std::vector<int>> cols(n);
  for (int i = 0; i < n; ++i) cols[i].push_back(i);
  for (const auto& g : groups)
    for (int c : g) {
      if (c < 0) continue;
      for (int r : g)
        if (r >= 0) cols[c].push_back(r);
    }
  for (const auto& [r, c] : entries) cols[c].push_back(r);
  CscMatrix m;
  m.n_ = n;
  m.col_.assign(n + 1, 0);
  for (int c = 0; c < n; ++c) {
    auto& v = cols[c];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    m.col_[c + 1] = m.col_[c] + static_cast<int>(v.size());
  }
  m.row_.reserve(m.col_[n]);
  for (auto& v : cols) {
    m.row_.insert(m.row_.end(), v.begin(), v.end());
    std::vector<int>().swap(v);
  }
  m.val_.assign(m.row_.size(), 0.0);

  m.rowptr_.assign(n + 1, 0);
  for (int r : m.row_) ++m.rowptr_[r + 1];
  for (int r = 0; r < n; ++r) m.rowptr_[r + 1] += m.rowptr_[r];
  m.rowpos_.resize(m.row_.size());
  m.rowcol_.resize(m.row_.size());
  std::vector<int> fill(m.rowptr_.begin(), m.rowptr_.end() - 1);
  for (int c = 0; c < n; ++c)
    for (int k = m.col_[c]; k < m.col_[c + 1]; ++k) {
      m.rowcol_[fill[m.row_[k]]] = c;
      m.rowpos_[fill[m.row_[k]]++] = k;
    }

  static std::atomic<std::uint64_t> next_id{1};
  m.pattern_id_ = next_id++;
  return m;
}

int CscMatrix::position(int row, int col) const {
  const auto first = row_.begin() + col_[col], last = row_.begin() + col_[col + 1];
  const auto it = std::lower_bound(first, last, row);
  if (it == last || *it != row)
    throw std::logic_error("CscMatrix: entry (" + std::to_string(row) + ", " + std::to_string(col) +
                           ") is not in the sparsity pattern");
  return static_cast<int>(it - row_.begin());
}

void CscMatrix::set_identity_row(int r) {
  for (int k = rowptr_[r]; k < rowptr_[r + 1]; ++k) {
    const int p = rowpos_[k];
    val_[p] = 0.0;
  }
  val_[position(r, r)] = 1.0;
}

Eigen::VectorXd CscMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n_);
  for (int c = 0; c < n_; ++c)
    for (int k = col_[c]; k < col_[c + 1]; ++k) y[row_[k]] += val_[k] * x[c];
  return y;
}

}  // namespace valvefsi::fem
