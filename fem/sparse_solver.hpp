#pragma once
// The linear solver Newton factorizes its Jacobian with: UMFPACK (fem/umfpack_lu, the default)
// or PETSc (fem/petsc_solver, where the build has it). "Factorize" is what the solver does once
// per Jacobian (an LU, or a preconditioner's set-up); "solve" is one right-hand side.

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

namespace valvefsi::fem {

struct LuStatistics {
  int symbolic_analyses = 0;
  int factorizations = 0;
  int solves = 0;
  double symbolic_seconds = 0, factor_seconds = 0, solve_seconds = 0;
  double lu_nonzeros = 0, flops = 0;  // of the last numeric factorization (UMFPACK)
  int strategy_used = 0;              // UMFPACK_STRATEGY_USED of the last analysis
  int iterations = 0;                 // Krylov iterations over all solves (PETSc)
};

class SparseSolver {
 public:
  virtual ~SparseSolver() = default;
  // Throws fem::SolveFailure if the matrix is singular or the solver fails.
  virtual void factorize(const CscMatrix& A) = 0;
  // A x = b with the last factorization; throws fem::SolveFailure if it fails.
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) = 0;
  virtual const LuStatistics& statistics() const = 0;
};

}  // namespace valvefsi::fem
