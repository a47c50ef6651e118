#include "fem/csc_matrix.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

namespace valvefsi::fem {

CscMatrix CscMatrix::from_couplings(int n, const std::vector<std::vector<int>>& groups,
                                    const std::vector<std::pair<int, int>>& entries) {
  // The groups of every unknown (compressed), then each column's rows gathered from its
  // groups with a marker, so that only the distinct rows (a few dozen) are sorted, not every
  // pair of every group (a P2/P1 column has each row from up to six cells).
  std::vector<int> start(n + 2, 0);
  for (const auto& g : groups)
    for (int c : g)
      if (c >= 0) ++start[c + 2];
  for (int c = 0; c < n; ++c) start[c + 2] += start[c + 1];
  std::vector<int> of(start[n + 1]);
  for (int gi = 0; gi < static_cast<int>(groups.size()); ++gi)
    for (int c : groups[gi])
      if (c >= 0) of[start[c + 1]++] = gi;
  // start[c] .. start[c + 1]: the groups of unknown c.
  std::vector<std::vector<int>> extra(n);
  for (const auto& [r, c] : entries) extra[c].push_back(r);

  CscMatrix m;
  m.n_ = n;
  m.col_.assign(n + 1, 0);
  std::vector<int> mark(n, -1), rows;
  for (int c = 0; c < n; ++c) {
    rows.clear();
    const auto take = [&](int r) {
      if (r >= 0 && mark[r] != c) mark[r] = c, rows.push_back(r);
    };
    take(c);
    for (int k = start[c]; k < start[c + 1]; ++k)
      for (int r : groups[of[k]]) take(r);
    for (int r : extra[c]) take(r);
    std::sort(rows.begin(), rows.end());
    m.row_.insert(m.row_.end(), rows.begin(), rows.end());
    m.col_[c + 1] = static_cast<int>(m.row_.size());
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
