#pragma once
// Newton's method on an assembled nonlinear system F(x) = 0. It knows no physics: the
// caller supplies one callback that assembles the residual and, when asked, the Jacobian
// (deal.II's assemble(matrix?, rhs?) pattern), so line search or a frozen Jacobian need
// no second assembly routine.

#include "fem/csc_matrix.hpp"
#include "fem/umfpack_lu.hpp"

#include <Eigen/Core>

#include <functional>
#include <utility>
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

// Linear inequality constraints g(x) = G x − b ≥ 0 (opening stops, contact) with reactions
// λ ≥ 0: the system solved is F(x) − Gᵀλ = 0, g ≥ 0, λ ≥ 0, λᵀg = 0. In every iteration
// the complementarity problem of the linearised step is solved exactly (fem/lcp_ipopt),
// so the step satisfies the linearised constraints; as they are linear, at convergence
// the constraints, the complementarity and the force balance F = Gᵀλ hold exactly.
struct InequalityConstraints {
  std::vector<std::vector<std::pair<int, double>>> rows;  // G, one sparse row per constraint
  Eigen::VectorXd b;
  Eigen::VectorXd lambda;  // out: the reactions at the solution
  int size() const { return static_cast<int>(rows.size()); }
  double value(int i, const Eigen::VectorXd& x) const {
    double g = -b[i];
    for (const auto& [c, v] : rows[i]) g += v * x[c];
    return g;
  }
};

// Fills F (always) and J (when J != nullptr) at x.
using AssembleFn = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J)>;

class NewtonSolver {
 public:
  explicit NewtonSolver(NewtonSettings settings) : settings_(settings) {}
  // Iterates from x (updated in place). Never throws for non-convergence: the report says
  // so and the caller (a time stepper) decides whether to cut the step or give up.
  NewtonReport solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble,
                     InequalityConstraints* constraints = nullptr);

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
