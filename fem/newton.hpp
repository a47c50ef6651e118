#pragma once
// Newton's method on an assembled nonlinear system F(x) = 0. It knows no physics: the
// caller supplies one callback that assembles the residual and, when asked, the Jacobian
// (deal.II's assemble(matrix?, rhs?) pattern), so line search or a frozen Jacobian need
// no second assembly routine.

#include "fem/csc_matrix.hpp"
#include "fem/umfpack_lu.hpp"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <utility>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::fem {

struct NewtonSettings {
  double rtol = 1e-10;      // converged when ||F||_2 <= max(atol, rtol ||F(x_0)||_2) (or at round-off:
                            // NewtonReport::round_off)
  double atol = 1e-10;
  int max_iterations = 25;
  double divergence_factor = 1e8;  // ||F|| > factor * ||F_0|| (or NaN) means divergence
  // Modified Newton: keep the factorization while ||F_k+1|| <= reuse_contraction ||F_k||.
  bool reuse_factorization = false;
  double reuse_contraction = 0.2;
  // Anderson acceleration of the iterations on a held factorization (reuse_factorization):
  // each step mixes the last `acceleration_depth` steps' (x, M⁻¹F) pairs so as to minimise the
  // linearised step (Walker & Ni 2011, type II; on a linear problem it is GMRES preconditioned
  // by the held M). 0: the plain modified-Newton step. The convergence test is unchanged, so
  // the converged solution is the same to the tolerance; only the iterations change.
  int acceleration_depth = 0;
  // The price of a fresh Jacobian and its factorization, in iterations on the held one. With it
  // (> 0), an iteration that contracts by less than reuse_contraction keeps the factorization
  // while the iterations its measured contraction still needs to reach the tolerance cost less
  // than that price; 0: a fresh Jacobian at once. Deterministic (a count, not a timing).
  double refactorization_cost = 0;
  // Backtracking: a step on a fresh Jacobian that does not reduce ||F|| is halved, up to
  // this many times, and the halving with the smallest ||F|| is kept (0: full steps only).
  // The Jacobian is exact, so such a step means the iterate is outside Newton's region of
  // quadratic convergence, where a full step can throw a near-singular mode (a leakage jet
  // in a closed valve's gap) far out and diverge; the converged solution is unchanged.
  int max_backtracks = 0;
  // The Jacobians through PETSc with these options (fem/petsc_solver.hpp) when petsc is set; UMFPACK
  // otherwise. An empty option string with petsc: MUMPS.
  bool petsc = false;
  std::string petsc_options = {};
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;                 // Jacobian solves
  std::vector<double> residual_norms; // ||F|| before each iteration and after the last
  int backtracks = 0;                 // step halvings taken (NewtonSettings::max_backtracks)
  int fresh_retries = 0;              // iterations redone on a fresh Jacobian without the gaps' curvature
  int solves = 1;                     // Newton solves this report sums up (a partitioned step's fluid solves)
  double constraint_seconds = 0;      // in the constraints' complementarity problems (Ipopt)
  std::string reason;                 // why it stopped, when not converged
  // > 0: converged at the residual's round-off instead of the tolerance: at max_iterations,
  // ||F|| had come below this, ε ||(|J| |x|)||_2 (the rounding of the terms that make F, which
  // grows as 1/Δt with the mass term: tiny steps after an impact), where iterating on cannot lower it.
  double round_off = 0;
};

// Inequality constraints g(x) ≥ 0 (opening stops, contact) with reactions λ ≥ 0: the
// system solved is F(x) − G(x)ᵀλ = 0, g ≥ 0, λ ≥ 0, λᵀg = 0, with G = ∂g/∂x. Each row is
// stored linearised, g_i(y) ≈ G_i y − b_i. Linear constraints (stops) are exact as stored.
// Nonlinear ones (contact gaps) set `relinearise`, which rewrites their rows and b at every
// iterate x so that G_i x − b_i = g_i(x) and G_i = ∇g_i(x).
// In every iteration the complementarity problem of the linearised step is solved exactly
// (fem/lcp_ipopt), so the step meets the linearised constraints. Newton's fixed point has a
// zero step, so there the linearisation is g itself: the constraints, the complementarity
// and the force balance F = Gᵀλ hold exactly at convergence. What is left at a finite
// iterate is the O(|Δx|²) of the last step; convergence is also required to bring every
// g_i(x) above −gap_tolerance.
struct InequalityConstraints {
  std::vector<std::vector<std::pair<int, double>>> rows;  // G, one sparse row per constraint
  Eigen::VectorXd b;
  Eigen::VectorXd lambda;  // out: the reactions at the solution
  std::function<void(const Eigen::VectorXd& x, InequalityConstraints& c)> relinearise;
  // Optional, with relinearise: adds Σ_i λ_i ∇²g_i(x), the curvature of nonlinear gaps under
  // the reactions λ of the last iterate (c.rows relinearised at x), through add(row, col,
  // value). Newton
  // subtracts it from a fresh Jacobian (the derivative of F − G(x)ᵀλ) once the active set
  // is the same at two iterates in a row, so that a gap curved in the unknowns (a point on
  // a rotating leaflet) under a large force, at an impact say, keeps Newton's quadratic
  // convergence: a sequential-quadratic-programming step.
  std::function<void(const Eigen::VectorXd& x, const InequalityConstraints& c, const Eigen::VectorXd& lambda,
                     const std::function<void(int, int, double)>& add)>
      curvature;
  // Largest violation accepted at convergence, in the constraints' units (m for gaps). The
  // default checks nothing: linear rows are met by every step to round-off.
  double gap_tolerance = std::numeric_limits<double>::infinity();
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
  // Throws std::runtime_error for settings.petsc in a build without PETSc.
  explicit NewtonSolver(NewtonSettings settings);
  // The linear solver of the Jacobians from now on (UMFPACK by default); drops what is held.
  void set_linear_solver(std::unique_ptr<SparseSolver> solver) {
    lu_ = std::move(solver);
    factorized_pattern_ = 0;
  }
  // Iterates from x (updated in place). Never throws for non-convergence, nor for a
  // fem::SolveFailure of the assembly or the factorization (an element inverted at an
  // iterate): the report says so and the caller (a time stepper) decides whether to cut the
  // step or give up.
  NewtonReport solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble,
                     InequalityConstraints* constraints = nullptr);

  const LuStatistics& lu_statistics() const { return lu_->statistics(); }
  // Forces a fresh Jacobian at the next solve (the operator changed, e.g. a new Δt).
  void invalidate_factorization() { factorized_pattern_ = 0; }
  // Whether a factorization of J's pattern is held for the next solve (modified Newton); J's
  // values are then the factorized matrix (a solve leaves the matrix it factorized last).
  bool holds_factorization(const CscMatrix& J) const {
    return settings_.reuse_factorization && factorized_pattern_ != 0 && factorized_pattern_ == J.pattern_id();
  }
  // Factorizes J and holds it, as a solve would have (a restart rebuilding what it held).
  void hold_factorization(const CscMatrix& J) {
    lu_->factorize(J);
    factorized_pattern_ = J.pattern_id();
  }
  const NewtonSettings& settings() const { return settings_; }

 private:
  NewtonSettings settings_;
  std::unique_ptr<SparseSolver> lu_;
  std::uint64_t factorized_pattern_ = 0;  // pattern of the factorization held, 0 = none
};

}  // namespace valvefsi::fem
