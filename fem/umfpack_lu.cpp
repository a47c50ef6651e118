#include "fem/umfpack_lu.hpp"

#include "fem/solve_failure.hpp"

#include <umfpack.h>

#include <malloc.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace valvefsi::fem {
static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>, "umfpack_dl_* indices are held as std::int64_t");
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
std::string status_text(int s) {
  switch (s) {
    case UMFPACK_WARNING_singular_matrix: return "matrix is singular";
    case UMFPACK_ERROR_out_of_memory: return "out of memory";
    case UMFPACK_ERROR_invalid_matrix: return "invalid matrix";
    default: return "status " + std::to_string(s);
  }
}
}  // namespace

namespace {
// Every numeric factorization frees UMFPACK's Numeric object (~100 MB at 50k unknowns) and
// allocates the next. glibc serves blocks that large by mmap and gives them back to the kernel
// when freed, so each factorization faulted ~28 000 fresh zeroed pages in: 0.60 s a
// factorization and 0.076 s a solve, against 0.24 s and 0.015 s with the memory kept
// (../shared/data/peers.md, "Where ValveFSI's factorization time went"). Large blocks are
// therefore taken from the heap, which keeps what is freed for the next factorization; the
// peak memory is the same, the resident memory stays at it. VALVEFSI_MALLOC_DEFAULT=1 in the
// environment keeps glibc's default, to measure the difference (README).
void keep_freed_memory() {
  static const bool once = [] {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    return true;
  }();
  (void)once;
}
}  // namespace

UmfpackLu::UmfpackLu() {
  if (!std::getenv("VALVEFSI_MALLOC_DEFAULT")) keep_freed_memory();
  static_assert(UMFPACK_CONTROL <= 20, "control array too small");
  umfpack_di_defaults(control_);
  // Taylor–Hood saddle-point patterns are structurally symmetric: the symmetric strategy
  // gives ~40 % less fill than the automatic choice (measured, ../shared/data/peers.md).
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control_[UMFPACK_IRSTEP] = 0;
}

UmfpackLu::~UmfpackLu() {
  free_numeric();
  free_symbolic();
}

void UmfpackLu::free_numeric() {
  if (numeric_) wide_ ? umfpack_dl_free_numeric(&numeric_) : umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
}
void UmfpackLu::free_symbolic() {
  if (symbolic_) wide_ ? umfpack_dl_free_symbolic(&symbolic_) : umfpack_di_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

void UmfpackLu::analyse(const CscMatrix& A) {
  const int n = A.size();
  const auto t0 = std::chrono::steady_clock::now();
  double info[UMFPACK_INFO];
  int s;
  if (wide_) {
    colptr64_.assign(A.colptr().begin(), A.colptr().end());
    rowind64_.assign(A.rowind().begin(), A.rowind().end());
    s = static_cast<int>(umfpack_dl_symbolic(n, n, colptr64_.data(), rowind64_.data(), A.values().data(), &symbolic_,
                                             control_, info));
  } else {
    s = umfpack_di_symbolic(n, n, A.colptr().data(), A.rowind().data(), A.values().data(), &symbolic_, control_, info);
  }
  stats_.strategy_used = static_cast<int>(info[UMFPACK_STRATEGY_USED]);
  if (s != UMFPACK_OK) throw SolveFailure("UMFPACK symbolic analysis failed: " + status_text(s));
  pattern_id_ = A.pattern_id();
  ++stats_.symbolic_analyses;
  stats_.symbolic_seconds += seconds_since(t0);
}

int UmfpackLu::numeric(const CscMatrix& A) {
  const auto t0 = std::chrono::steady_clock::now();
  double info[UMFPACK_INFO];
  const int s = wide_ ? static_cast<int>(umfpack_dl_numeric(colptr64_.data(), rowind64_.data(), A.values().data(),
                                                            symbolic_, &numeric_, control_, info))
                      : umfpack_di_numeric(A.colptr().data(), A.rowind().data(), A.values().data(), symbolic_,
                                           &numeric_, control_, info);
  stats_.lu_nonzeros = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
  stats_.flops = info[UMFPACK_FLOPS];
  stats_.factor_seconds += seconds_since(t0);
  ++stats_.factorizations;
  return s;
}

void UmfpackLu::factorize(const CscMatrix& A) {
  if (!symbolic_ || pattern_id_ != A.pattern_id()) {
    free_numeric();
    free_symbolic();
    wide_ = false;
    analyse(A);
  }
  free_numeric();
  int s = numeric(A);
  if (s == UMFPACK_ERROR_out_of_memory && !wide_) {
    // The int version addresses its Numeric object with int offsets, which a 3D factorization of
    // ~10^5 unknowns outgrows long before the machine's memory (146 669 P2/P1 unknowns failed at
    // 2.5 GB): analyse and factorize again with 64-bit indices, for this pattern from now on.
    // The 2D cases never get here, so their factorizations stay the int version's to the bit.
    free_numeric();
    free_symbolic();
    wide_ = true;
    analyse(A);
    s = numeric(A);
  }
  if (s != UMFPACK_OK) {
    free_numeric();
    throw SolveFailure("UMFPACK factorization failed: " + status_text(s));
  }
  matrix_ = &A;
}

Eigen::VectorXd UmfpackLu::solve(const Eigen::VectorXd& b) {
  if (!numeric_) throw std::logic_error("UmfpackLu::solve before factorize");
  Eigen::VectorXd x(b.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = b.size();
  if (w_.size() != 5 * n) w_.resize(5 * n);  // 5n: enough with iterative refinement too
  if (!wide_ && wi_.size() != n) wi_.resize(n);
  if (wide_ && wi64_.size() != n) wi64_.resize(n);
  const int s = wide_ ? static_cast<int>(umfpack_dl_wsolve(UMFPACK_A, colptr64_.data(), rowind64_.data(),
                                                           matrix_->values().data(), x.data(), b.data(), numeric_,
                                                           control_, nullptr, wi64_.data(), w_.data()))
                      : umfpack_di_wsolve(UMFPACK_A, matrix_->colptr().data(), matrix_->rowind().data(),
                                          matrix_->values().data(), x.data(), b.data(), numeric_, control_, nullptr,
                                          wi_.data(), w_.data());
  stats_.solve_seconds += seconds_since(t0);
  ++stats_.solves;
  if (s != UMFPACK_OK) throw SolveFailure("UMFPACK solve failed: " + status_text(s));
  return x;
}

}  // namespace valvefsi::fem
