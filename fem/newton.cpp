#include "fem/newton.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::fem {

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble) {
  NewtonReport rep;
  Eigen::VectorXd F(x.size());
  const bool reuse = settings_.reuse_factorization && factorized_pattern_ == J.pattern_id();
  // With a held factorization only the residual is needed; otherwise the Jacobian too.
  bool jacobian_current = !reuse;
  assemble(x, F, jacobian_current ? &J : nullptr);
  const double f0 = F.norm();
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
    if (f <= target) {
      rep.converged = true;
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
    x -= lu_.solve(F);
    ++rep.iterations;
    const double f_prev = f;
    // Full Newton: the Jacobian comes with the residual. Modified Newton: the residual
    // alone, and a fresh Jacobian only when the held factorization stops contracting.
    jacobian_current = !settings_.reuse_factorization;
    assemble(x, F, jacobian_current ? &J : nullptr);
    f = F.norm();
    if (settings_.reuse_factorization && f > settings_.reuse_contraction * f_prev && f > target) {
      assemble(x, F, &J);
      jacobian_current = true;
    }
    rep.residual_norms.push_back(f);
  }
}

}  // namespace valvefsi::fem
