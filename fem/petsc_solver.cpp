#include "fem/petsc_solver.hpp"

#include "fem/mpi_ranks.hpp"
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
  // Under mpirun: this rank's rows [r0, r1) of a distributed matrix, and the solution gathered
  // to every rank (each holds the whole of it, as Newton does).
  bool distributed = false;
  PetscInt r0 = 0, r1 = 0;
  Vec x_all = nullptr;
  VecScatter gather = nullptr;
  void destroy() {
    if (A) KSPReset(ksp), MatDestroy(&A), VecDestroy(&b), VecDestroy(&x);
    if (gather) VecScatterDestroy(&gather), VecDestroy(&x_all);
  }
  void create_matrix(int n);
  void set_values();
};

// Serial: PETSc's arrays are ours. Distributed: the owned rows, preallocated from the pattern.
void PetscSolver::State::create_matrix(int n) {
  if (!distributed) {
    check(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, rowptr.data(), col.data(), values.data(), &A),
          "MatCreateSeqAIJWithArrays");
    check(MatCreateVecs(A, &x, &b), "MatCreateVecs");
    return;
  }
  const Ranks p = ranks();
  r0 = static_cast<PetscInt>(static_cast<long>(n) * p.rank / p.size);
  r1 = static_cast<PetscInt>(static_cast<long>(n) * (p.rank + 1) / p.size);
  std::vector<PetscInt> diagonal(r1 - r0, 0), off(r1 - r0, 0);
  for (PetscInt i = r0; i < r1; ++i)
    for (PetscInt k = rowptr[i]; k < rowptr[i + 1]; ++k) ++(col[k] >= r0 && col[k] < r1 ? diagonal : off)[i - r0];
  check(MatCreateAIJ(PETSC_COMM_WORLD, r1 - r0, r1 - r0, n, n, 0, diagonal.data(), 0, off.data(), &A), "MatCreateAIJ");
  check(MatCreateVecs(A, &x, &b), "MatCreateVecs");
  check(VecScatterCreateToAll(x, &gather, &x_all), "VecScatterCreateToAll");
}

void PetscSolver::State::set_values() {
  if (!distributed) return;  // the arrays are the matrix's
  for (PetscInt i = r0; i < r1; ++i)
    check(MatSetValues(A, 1, &i, rowptr[i + 1] - rowptr[i], col.data() + rowptr[i], values.data() + rowptr[i],
                       INSERT_VALUES),
          "MatSetValues");
}

PetscSolver::PetscSolver(const std::string& options) : s_(std::make_unique<State>()) {
  initialize_once();
  check(PetscOptionsInsertString(nullptr, options.c_str()), "reading the options");
  s_->distributed = ranks().size > 1;
  check(KSPCreate(s_->distributed ? PETSC_COMM_WORLD : PETSC_COMM_SELF, &s_->ksp), "KSPCreate");
}

PetscSolver::~PetscSolver() {
  s_->destroy();
  if (s_->ksp) KSPDestroy(&s_->ksp);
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
    s_->destroy();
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
    s_->create_matrix(n);
    s_->pattern = A.pattern_id();
    ++stats_.symbolic_analyses;
  }
  for (std::size_t k = 0; k < s_->to_csr.size(); ++k) s_->values[s_->to_csr[k]] = A.values()[k];
  s_->set_values();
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
  const Eigen::Index first = s_->distributed ? s_->r0 : 0, last = s_->distributed ? s_->r1 : rhs.size();
  for (Eigen::Index i = first; i < last; ++i) p[i - first] = rhs[i];
  check(VecRestoreArray(s_->b, &p), "VecRestoreArray");
  check(KSPSolve(s_->ksp, s_->b, s_->x), "KSPSolve");
  KSPConvergedReason reason;
  KSPGetConvergedReason(s_->ksp, &reason);
  PetscInt its = 0;
  KSPGetIterationNumber(s_->ksp, &its);
  stats_.iterations += static_cast<int>(its);
  if (reason < 0) throw SolveFailure("PETSc: the linear solve did not converge (" + std::string(KSPConvergedReasons[reason]) + ")");
  Vec whole = s_->x;
  if (s_->distributed) {
    check(VecScatterBegin(s_->gather, s_->x, s_->x_all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    check(VecScatterEnd(s_->gather, s_->x, s_->x_all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    whole = s_->x_all;
  }
  Eigen::VectorXd out(rhs.size());
  const PetscScalar* q = nullptr;
  check(VecGetArrayRead(whole, &q), "VecGetArrayRead");
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = q[i];
  check(VecRestoreArrayRead(whole, &q), "VecRestoreArrayRead");
  stats_.solve_seconds += seconds_since(t0);
  ++stats_.solves;
  return out;
}

}  // namespace valvefsi::fem
