#pragma once
// The one interface every physical model offers to the monolithic solver: its sparsity
// couplings and its additions to the residual F(x) and (optionally) the Jacobian dF/dx.
// Models are summed into one system; the Newton solver only sees the sum.

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

#include <vector>

namespace valvefsi::fem {

class ResidualModel {
 public:
  virtual ~ResidualModel() = default;
  // Appends groups of mutually coupled unknowns (every pair gets a matrix entry).
  virtual void add_couplings(std::vector<std::vector<int>>& groups) const = 0;
  // F += this model's residual at x; J += its Jacobian when J != nullptr.
  virtual void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) const = 0;
};

}  // namespace valvefsi::fem
