#include "fem/newton.hpp"

#include "fem/lcp_ipopt.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::fem {

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble,
                                 InequalityConstraints* constraints) {
  NewtonReport rep;
  Eigen::VectorXd F(x.size());
  const int m = constraints ? constraints->size() : 0;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  auto relinearise = [&]() {
    if (constraints && constraints->relinearise) constraints->relinearise(x, *constraints);
  };
  // The largest violation of the constraints at x (0 when all hold).
  auto violation = [&]() {
    double v = 0;
    for (int i = 0; i < m; ++i) v = std::max(v, -constraints->value(i, x));
    return v;
  };
  // The residual of the constrained system, F − Gᵀλ, is what the convergence test sees.
  auto reacted = [&](Eigen::VectorXd& R) {
    for (int i = 0; i < m; ++i)
      for (const auto& [c, v] : constraints->rows[i]) R[c] -= v * lambda[i];
  };
  const bool reuse = settings_.reuse_factorization && factorized_pattern_ == J.pattern_id();
  // With a held factorization only the residual is needed; otherwise the Jacobian too.
  bool jacobian_current = !reuse;
  assemble(x, F, jacobian_current ? &J : nullptr);
  relinearise();
  Eigen::VectorXd Fr = F;
  reacted(Fr);
  const double f0 = Fr.norm();
  rep.residual_norms.push_back(f0);
  const double target = std::max(settings_.atol, settings_.rtol * f0);
  double f = f0;
  auto refactorize = [&]() -> bool {
    try {
      lu_.factorize(J);
    } catch (const std::runtime_error& e) {
      rep.reason = e.what();
      factorized_pattern_ = 0;
      return false;
    }
    factorized_pattern_ = J.pattern_id();
    return true;
  };
  while (true) {
    if (!std::isfinite(f)) {
      rep.reason = "residual is not finite";
      factorized_pattern_ = 0;
      return rep;
    }
    if (f <= target && (m == 0 || violation() <= constraints->gap_tolerance)) {
      rep.converged = true;
      if (constraints) constraints->lambda = lambda;
      return rep;
    }
    if (f > settings_.divergence_factor * std::max(f0, settings_.atol)) {
      rep.reason = "residual grew from " + std::to_string(f0) + " to " + std::to_string(f);
      factorized_pattern_ = 0;
      return rep;
    }
    if (rep.iterations >= settings_.max_iterations) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "no convergence in %d iterations (|F| = %.3e, target %.3e)",
                    rep.iterations, f, target);
      rep.reason = buf;
      factorized_pattern_ = 0;
      return rep;
    }
    if (jacobian_current) {
      if (!refactorize()) return rep;
    }
    const Eigen::VectorXd d0 = lu_.solve(F);  // the unconstrained step is −d0
    if (m == 0) {
      x -= d0;
    } else {
      // Gaps the unconstrained step would leave, and W = G J⁻¹ Gᵀ.
      Eigen::VectorXd g_hat(m);
      Eigen::MatrixXd C(x.size(), m), W(m, m);
      for (int j = 0; j < m; ++j) {
        g_hat[j] = constraints->value(j, x - d0);
        Eigen::VectorXd gj = Eigen::VectorXd::Zero(x.size());
        for (const auto& [c, v] : constraints->rows[j]) gj[c] = v;
        C.col(j) = lu_.solve(gj);
      }
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
          double w = 0;
          for (const auto& [c, v] : constraints->rows[i]) w += v * C(c, j);
          W(i, j) = w;
        }
      const LcpResult lcp = solve_lcp(W, g_hat);
      if (!lcp.solved) {
        rep.reason = "constraint subproblem: " + lcp.message;
        factorized_pattern_ = 0;
        return rep;
      }
      lambda = lcp.lambda;
      x += -d0 + C * lambda;
    }
    ++rep.iterations;
    const double f_prev = f;
    // Full Newton: the Jacobian comes with the residual. Modified Newton: the residual
    // alone, and a fresh Jacobian only when the held factorization stops contracting.
    jacobian_current = !settings_.reuse_factorization;
    assemble(x, F, jacobian_current ? &J : nullptr);
    relinearise();
    Fr = F;
    reacted(Fr);
    f = Fr.norm();
    if (settings_.reuse_factorization && f > settings_.reuse_contraction * f_prev && f > target) {
      assemble(x, F, &J);
      jacobian_current = true;
    }
    rep.residual_norms.push_back(f);
  }
}

}  // namespace valvefsi::fem
