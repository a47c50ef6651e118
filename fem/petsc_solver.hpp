#pragma once
// The Jacobian solved through PETSc (Debian's libpetsc-real-dev, with MUMPS and hypre): any of
// its KSP and PC choices, set by the options string as PETSc users write them, e.g.
//   "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"       (a direct solve)
//   "-ksp_type fgmres -ksp_rtol 1e-10 -ksp_gmres_restart 300 -pc_type fieldsplit
//    -pc_fieldsplit_detect_saddle_point -pc_fieldsplit_type schur -pc_fieldsplit_schur_fact_type upper
//    -pc_fieldsplit_schur_precondition self -fieldsplit_0_ksp_type gmres -fieldsplit_0_ksp_max_it 30
//    -fieldsplit_0_ksp_rtol 1e-3 -fieldsplit_0_pc_type ilu -fieldsplit_1_ksp_type preonly
//    -fieldsplit_1_pc_type lsc -fieldsplit_1_lsc_pc_type hypre"            (Taylor–Hood's blocks)
// The last: Elman's least-squares commutator for the Schur complement (AMG on B Bᵀ), ILU-GMRES
// on the velocity block. AMG (hypre, gamg) on the velocity block fails from the second Newton
// Jacobian of 3D-1Z on: its convection at cell Péclet numbers of 2-13, without SUPG
// (validation/README.md, 3D).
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
