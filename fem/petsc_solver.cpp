#include "fem/petsc_solver.hpp"

#include "fem/solve_failure.hpp"

#include <petscksp.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace valvefsi::fem {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void check(PetscErrorCode e, const char* what) {
  if (e != 0) throw SolveFailure(std::string("PETSc: ") + what + " failed (error " + std::to_string(e) + ")");
}

void initialize_once() {
  static const bool once = [] {
    PetscBool done = PETSC_FALSE;
    PetscInitialized(&done);
    if (!done) check(PetscInitializeNoArguments(), "PetscInitialize");
    return true;
  }();
  (void)once;
}

}  // namespace

struct PetscSolver::State {
  Mat A = nullptr;
  KSP ksp = nullptr;
  Vec b = nullptr, x = nullptr;
  std::uint64_t pattern = 0;
  std::vector<PetscInt> rowptr, col;
  std::vector<PetscScalar> values;
  std::vector<std::size_t> to_csr;  // CSC position k -> CSR position
};

PetscSolver::PetscSolver(const std::string& options) : s_(std::make_unique<State>()) {
  initialize_once();
  check(PetscOptionsInsertString(nullptr, options.c_str()), "reading the options");
  check(KSPCreate(PETSC_COMM_SELF, &s_->ksp), "KSPCreate");
}

PetscSolver::~PetscSolver() {
  if (s_->ksp) KSPDestroy(&s_->ksp);
  if (s_->A) MatDestroy(&s_->A);
  if (s_->b) VecDestroy(&s_->b);
  if (s_->x) VecDestroy(&s_->x);
}

void PetscSolver::factorize(const CscMatrix& A) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = A.size();
  const auto& cp = A.colptr();
  const auto& ri = A.rowind();
  const bool fresh = s_->pattern != A.pattern_id();
  if (fresh) {
    // The CSR of the pattern, columns sorted in each row (the CSC is walked column by column).
    // A new pattern (a remesh) may change the size: the KSP forgets the old operator first.
    if (s_->A) KSPReset(s_->ksp), MatDestroy(&s_->A), VecDestroy(&s_->b), VecDestroy(&s_->x);
    s_->rowptr.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int k = 0; k < cp[n]; ++k) ++s_->rowptr[static_cast<std::size_t>(ri[k]) + 1];
    for (int i = 0; i < n; ++i) s_->rowptr[i + 1] += s_->rowptr[i];
    std::vector<PetscInt> next(s_->rowptr.begin(), s_->rowptr.end() - 1);
    s_->col.resize(static_cast<std::size_t>(cp[n]));
    s_->values.resize(static_cast<std::size_t>(cp[n]));
    s_->to_csr.resize(static_cast<std::size_t>(cp[n]));
    for (int j = 0; j < n; ++j)
      for (int k = cp[j]; k < cp[j + 1]; ++k) {
        const auto at = static_cast<std::size_t>(next[ri[k]]++);
        s_->col[at] = j;
        s_->to_csr[k] = at;
      }
    check(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, s_->rowptr.data(), s_->col.data(), s_->values.data(), &s_->A),
          "MatCreateSeqAIJWithArrays");
    check(MatCreateVecs(s_->A, &s_->x, &s_->b), "MatCreateVecs");
    s_->pattern = A.pattern_id();
    ++stats_.symbolic_analyses;
  }
  for (std::size_t k = 0; k < s_->to_csr.size(); ++k) s_->values[s_->to_csr[k]] = A.values()[k];
  // The values changed under PETSc's arrays: an assembly marks the matrix new, so that the next
  // set-up factorizes (or sets the preconditioner up) again.
  check(MatAssemblyBegin(s_->A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(s_->A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check(KSPSetOperators(s_->ksp, s_->A, s_->A), "KSPSetOperators");
  if (fresh) check(KSPSetFromOptions(s_->ksp), "KSPSetFromOptions");  // the options once per pattern
  check(KSPSetUp(s_->ksp), "KSPSetUp (the factorization or the preconditioner)");
  stats_.factor_seconds += seconds_since(t0);
  ++stats_.factorizations;
}

Eigen::VectorXd PetscSolver::solve(const Eigen::VectorXd& rhs) {
  const auto t0 = std::chrono::steady_clock::now();
  PetscScalar* p = nullptr;
  check(VecGetArray(s_->b, &p), "VecGetArray");
  for (Eigen::Index i = 0; i < rhs.size(); ++i) p[i] = rhs[i];
  check(VecRestoreArray(s_->b, &p), "VecRestoreArray");
  check(KSPSolve(s_->ksp, s_->b, s_->x), "KSPSolve");
  KSPConvergedReason reason;
  KSPGetConvergedReason(s_->ksp, &reason);
  PetscInt its = 0;
  KSPGetIterationNumber(s_->ksp, &its);
  stats_.iterations += static_cast<int>(its);
  if (reason < 0) throw SolveFailure("PETSc: the linear solve did not converge (" + std::string(KSPConvergedReasons[reason]) + ")");
  Eigen::VectorXd out(rhs.size());
  const PetscScalar* q = nullptr;
  check(VecGetArrayRead(s_->x, &q), "VecGetArrayRead");
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = q[i];
  check(VecRestoreArrayRead(s_->x, &q), "VecRestoreArrayRead");
  stats_.solve_seconds += seconds_since(t0);
  ++stats_.solves;
  return out;
}

}  // namespace valvefsi::fem
