#pragma once
// Newton's method on an assembled nonlinear system F(x) = 0. It knows no physics: the
// caller supplies one callback that assembles the residual and, when asked, the Jacobian
// (deal.II's assemble(matrix?, rhs?) pattern), so line search or a frozen Jacobian need
// no second assembly routine.

#include "fem/csc_matrix.hpp"
#include "fem/umfpack_lu.hpp"

#include <Eigen/Core>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::fem {

struct NewtonSettings {
  double rtol = 1e-10;      // converged when ||F||_2 <= max(atol, rtol ||F(x_0)||_2)
  double atol = 1e-10;
  int max_iterations = 25;
  double divergence_factor = 1e8;  // ||F|| > factor * ||F_0|| (or NaN) means divergence
  // Modified Newton: keep the factorization while ||F_k+1|| <= reuse_contraction ||F_k||.
  bool reuse_factorization = false;
  double reuse_contraction = 0.2;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;                 // Jacobian solves
  std::vector<double> residual_norms; // ||F|| before each iteration and after the last
  std::string reason;                 // why it stopped, when not converged
};

// Fills F (always) and J (when J != nullptr) at x.
using AssembleFn = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J)>;

class NewtonSolver {
 public:
  explicit NewtonSolver(NewtonSettings settings) : settings_(settings) {}
  // Iterates from x (updated in place). Never throws for non-convergence: the report says
  // so and the caller (a time stepper) decides whether to cut the step or give up.
  NewtonReport solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble);

  const LuStatistics& lu_statistics() const { return lu_.statistics(); }
  // Forces a fresh Jacobian at the next solve (the operator changed, e.g. a new Δt).
  void invalidate_factorization() { factorized_pattern_ = 0; }
  const NewtonSettings& settings() const { return settings_; }

 private:
  NewtonSettings settings_;
  UmfpackLu lu_;
  std::uint64_t factorized_pattern_ = 0;  // pattern of the factorization held, 0 = none
};

}  // namespace valvefsi::fem
