#pragma once
// Jacobian columns by central differences of the residual, for unknowns whose exact
// derivative would need the shape derivative of every element: a body coordinate that moves
// the whole mesh (through the mesh motion and the mesh velocity). The other columns stay as
// the assembly gives them (exact).

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace valvefsi::fem {

// evaluate(x, F, J): the residual at x and, when J != nullptr, its Jacobian (exact in every
// column but `columns`). Fills F and J at x, J's `columns` replaced by (F(x + h e_c) −
// F(x − h e_c)) / 2h with h = steps[k] for columns[k]: two evaluations per column, before
// the one at x (so whatever state evaluate leaves behind is x's).
void assemble_with_differenced_columns(
    const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix& J, const std::vector<int>& columns,
    const std::vector<double>& steps,
    const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&, CscMatrix*)>& evaluate);

}  // namespace valvefsi::fem
