#include "fem/newton.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::fem {

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble) {
  NewtonReport rep;
  Eigen::VectorXd F(x.size());
  assemble(x, F, &J);
  const double f0 = F.norm();
  rep.residual_norms.push_back(f0);
  const double target = std::max(settings_.atol, settings_.rtol * f0);
  double f = f0;
  while (true) {
    if (!std::isfinite(f)) {
      rep.reason = "residual is not finite";
      return rep;
    }
    if (f <= target) {
      rep.converged = true;
      return rep;
    }
    if (f > settings_.divergence_factor * std::max(f0, settings_.atol)) {
      rep.reason = "residual grew from " + std::to_string(f0) + " to " + std::to_string(f);
      return rep;
    }
    if (rep.iterations >= settings_.max_iterations) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "no convergence in %d iterations (|F| = %.3e, target %.3e)",
                    rep.iterations, f, target);
      rep.reason = buf;
      return rep;
    }
    try {
      lu_.factorize(J);
    } catch (const std::runtime_error& e) {
      rep.reason = e.what();
      return rep;
    }
    x -= lu_.solve(F);
    ++rep.iterations;
    // Assemble the Jacobian together with the residual; the last one is wasted only once
    // per solve, and the assembly costs far less than a factorization.
    assemble(x, F, &J);
    f = F.norm();
    rep.residual_norms.push_back(f);
  }
}

}  // namespace valvefsi::fem
