#pragma once
// Sparse LU of a CscMatrix with UMFPACK. The symbolic analysis (ordering) is kept and
// reused for every later factorization of a matrix with the same pattern_id, which is
// the common case: the pattern only changes when the mesh does.

#include "fem/sparse_solver.hpp"

#include <cstdint>
#include <vector>

namespace valvefsi::fem {

class UmfpackLu final : public SparseSolver {
 public:
  UmfpackLu();
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // Numeric factorization (symbolic analysis first if the pattern is new).
  // Throws std::runtime_error if the matrix is singular or UMFPACK fails.
  void factorize(const CscMatrix& A) override;
  // Solves A x = b with the last factorization (with iterative refinement off).
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override;

  const LuStatistics& statistics() const override { return stats_; }

 private:
  void free_numeric();
  void free_symbolic();
  void analyse(const CscMatrix& A);
  int numeric(const CscMatrix& A);  // UMFPACK's status

  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  std::uint64_t pattern_id_ = 0;
  const CscMatrix* matrix_ = nullptr;
  double control_[20];
  LuStatistics stats_;
  std::vector<int> wi_;      // umfpack_di_wsolve's workspace, kept across solves
  std::vector<double> w_;
  // 64-bit indices (umfpack_dl_*) for the pattern in use, once the int version ran out of the
  // addresses of its Numeric object (large 3D factorizations).
  bool wide_ = false;
  std::vector<std::int64_t> colptr64_, rowind64_, wi64_;
};

}  // namespace valvefsi::fem
