#pragma once
// Dirichlet conditions on single unknowns, imposed by row replacement: the residual row
// becomes x_d − g_d and the Jacobian row the identity. Columns are left as assembled, so
// a Newton step started from any x converges to x_d = g_d in one iteration and the
// unreduced residual at those rows (the reaction) stays available before apply().

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

#include <vector>

namespace valvefsi::fem {

class DirichletConditions {
 public:
  void clear() { dofs_.clear(), values_.clear(); }
  void add(int dof, double value) { dofs_.push_back(dof), values_.push_back(value); }
  void set_values(Eigen::VectorXd& x) const {
    for (std::size_t k = 0; k < dofs_.size(); ++k) x[dofs_[k]] = values_[k];
  }
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) const {
    for (std::size_t k = 0; k < dofs_.size(); ++k) {
      F[dofs_[k]] = x[dofs_[k]] - values_[k];
      if (J) J->set_identity_row(dofs_[k]);
    }
  }
  const std::vector<int>& dofs() const { return dofs_; }

 private:
  std::vector<int> dofs_;
  std::vector<double> values_;
};

}  // namespace valvefsi::fem
