#pragma once
// The Jacobian solved through PETSc (Debian's libpetsc-real-dev, with MUMPS and hypre): any of
// its KSP and PC choices, set by the options string as PETSc users write them, e.g.
//   "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"       (a direct solve)
//   "-ksp_type gmres -ksp_rtol 1e-12 -pc_type fieldsplit -pc_fieldsplit_detect_saddle_point
//    -pc_fieldsplit_type schur -pc_fieldsplit_schur_precondition selfp
//    -fieldsplit_0_pc_type hypre -fieldsplit_1_pc_type jacobi"             (Taylor–Hood's blocks)
// The matrix is copied from the CscMatrix into PETSc's CSR once per pattern and its values at
// every factorization. Under mpirun (fem/mpi_ranks.hpp) each rank holds the whole (summed)
// matrix and gives PETSc its own block of rows of a distributed matrix; the solution is gathered
// back to every rank. Only in a build that found PETSc (VALVEFSI_HAVE_PETSC).
//
// In `valvefsi` (linked to Ipopt) PETSc's MUMPS calls resolve to the sequential MUMPS Debian's
// Ipopt brings, which serves one process; `valvefsi-mpi` has the parallel one.

#include "fem/sparse_solver.hpp"

#include <memory>
#include <string>

namespace valvefsi::fem {

class PetscSolver final : public SparseSolver {
 public:
  // Initializes PETSc once per process; `options` are inserted into its options database.
  explicit PetscSolver(const std::string& options);
  ~PetscSolver() override;
  PetscSolver(const PetscSolver&) = delete;
  PetscSolver& operator=(const PetscSolver&) = delete;

  void factorize(const CscMatrix& A) override;
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override;
  const LuStatistics& statistics() const override { return stats_; }

 private:
  struct State;
  std::unique_ptr<State> s_;
  LuStatistics stats_;
};

}  // namespace valvefsi::fem
