#include "fem/newton.hpp"

#include "fem/lcp_ipopt.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::fem {

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble,
                                 InequalityConstraints* constraints) {
  NewtonReport rep;
  Eigen::VectorXd F(x.size()), Fr;  // F, and F − Gᵀλ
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
  // F (and J when asked) at x, the constraints relinearised there, and ||F − Gᵀλ||.
  auto evaluate = [&](bool with_jacobian) {
    assemble(x, F, with_jacobian ? &J : nullptr);
    relinearise();
    Fr = F;
    reacted(Fr);
    return Fr.norm();
  };
  const bool reuse = settings_.reuse_factorization && factorized_pattern_ == J.pattern_id();
  // With a held factorization only the residual is needed; otherwise the Jacobian too.
  bool jacobian_current = !reuse;
  const double f0 = evaluate(jacobian_current);
  rep.residual_norms.push_back(f0);
  const double target = std::max(settings_.atol, settings_.rtol * f0);
  std::vector<char> active(m, 0);  // λ_i > 0 at the last iterate
  bool settled = false;            // and at the one before
  // The factorization held includes the gaps' curvature; and whether, in this solve, that
  // curvature has made a contact subproblem unsolvable (it is then left out).
  bool curved = false, curvature_failed = false;
  double f = f0;
  // G_i · v, and J⁻¹ G_iᵀ on the held factorization.
  auto row_dot = [&](int i, const Eigen::VectorXd& v) {
    double w = 0;
    for (const auto& [c, val] : constraints->rows[i]) w += val * v[c];
    return w;
  };
  auto solve_row = [&](int i) {
    Eigen::VectorXd gi = Eigen::VectorXd::Zero(x.size());
    for (const auto& [c, v] : constraints->rows[i]) gi[c] = v;
    return Eigen::VectorXd(lu_.solve(gi));
  };
  // W_ii > 0 for every contact with a force at the last iterate, on the held factorization.
  auto compliances_positive = [&]() {
    for (int i = 0; i < m; ++i)
      if (active[i] && !(row_dot(i, solve_row(i)) > 0)) return false;
    return true;
  };
  // Takes the curvature added at this iterate out of J again (x, λ and the rows unchanged).
  auto uncurve = [&]() {
    constraints->curvature(x, *constraints, lambda, [&J](int r, int c, double v) { J.add(r, c, v); });
    curved = false;
  };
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
      // Only once the active set has settled (the same at the last two iterates): with a set
      // still changing, the last reactions are the wrong ones to curve the matrix with.
      curved = m > 0 && constraints->curvature && settled && !curvature_failed;
      if (curved) constraints->curvature(x, *constraints, lambda, [&J](int r, int c, double v) { J.add(r, c, -v); });
      if (!refactorize()) return rep;
      // The curvature under large reactions can make the matrix indefinite along a pressed
      // contact's normal (its compliance W_ii = G_i J⁻¹ G_iᵀ ≤ 0). The complementarity
      // problem then picks the wrong one of its solutions (or has none): an active contact
      // whose own force would close it. Such a step is no SQP step; drop the curvature for
      // the rest of this solve. (Where the constrained equilibrium is stable, the matrix
      // stays positive along the contact's tangents, which the plain step also respects.)
      if (curved && !compliances_positive()) {
        curvature_failed = true;
        ++rep.fresh_retries;
        uncurve();
        if (!refactorize()) return rep;
      }
    }
    // A step on a held (stale) factorization that makes the residual grow is undone, and
    // taken again from the same iterate with a fresh Jacobian: the stale one may be far off
    // (a previous time step's), and judging divergence on its step would cut a good step.
    const bool stale = !jacobian_current;
    const bool may_backtrack = !stale && settings_.max_backtracks > 0;
    const Eigen::VectorXd x_before = stale || may_backtrack ? x : Eigen::VectorXd(), lambda_before = lambda;
    const std::vector<char> active_before = active;
    const bool settled_before = settled;
    const Eigen::VectorXd d0 = lu_.solve(F);  // the unconstrained step is −d0
    if (m == 0) {
      x -= d0;
    } else {
      // Gaps the unconstrained step would leave. Only the constraints it would violate, S,
      // enter W = G_S J⁻¹ G_Sᵀ (one back-substitution each); a constraint the corrected step
      // then violates joins S, and the small problem is solved again. At the end every gap
      // of the step holds, and those outside S carry no force, so this is the complementarity
      // problem of all m constraints, at the cost of the active ones.
      Eigen::VectorXd g_hat(m);
      for (int j = 0; j < m; ++j) g_hat[j] = constraints->value(j, x - d0);
      const double tol = 1e-13 * std::max(1.0, g_hat.cwiseAbs().maxCoeff());
      std::vector<int> S;
      for (int j = 0; j < m; ++j)
        if (g_hat[j] < -tol) S.push_back(j);
      bool retry_fresh = false;
      std::vector<Eigen::VectorXd> C;  // J⁻¹ G_jᵀ for j in S, in S's order
      Eigen::VectorXd dx = Eigen::VectorXd::Zero(x.size()), lambda_s;
      while (!S.empty()) {
        for (std::size_t k = C.size(); k < S.size(); ++k) C.push_back(solve_row(S[k]));
        const int s = static_cast<int>(S.size());
        Eigen::MatrixXd W(s, s);
        Eigen::VectorXd gs(s);
        for (int i = 0; i < s; ++i) {
          gs[i] = g_hat[S[i]];
          for (int j = 0; j < s; ++j) W(i, j) = row_dot(S[i], C[j]);
        }
        const LcpResult lcp = solve_lcp(W, gs);
        if (!lcp.solved && (stale || curved)) {
          // The matrix, not the iterate, may be at fault: a held factorization from another
          // iterate, or the curvature Σλ∇²g under reactions large enough to make a contact's
          // compliance W_ii negative (a compressed offset point on a beam). Solve this
          // iteration again on x's own Jacobian without the curvature: assembled afresh for
          // a held factorization, the curvature taken out of a curved one.
          curvature_failed = curvature_failed || curved;
          if (stale) evaluate(true);
          else uncurve();
          jacobian_current = true;
          ++rep.fresh_retries;
          retry_fresh = true;
          break;
        }
        if (!lcp.solved) {
          rep.reason = "constraint subproblem: " + lcp.message;
          factorized_pattern_ = 0;
          return rep;
        }
        lambda_s = lcp.lambda;
        dx.setZero();
        for (int j = 0; j < s; ++j) dx += lambda_s[j] * C[j];
        const std::size_t before = S.size();
        std::vector<char> in(m, 0);
        for (int j : S) in[j] = 1;
        for (int i = 0; i < m; ++i)
          if (!in[i] && g_hat[i] + row_dot(i, dx) < -tol) S.push_back(i);
        if (S.size() == before) break;
      }
      if (retry_fresh) continue;
      lambda.setZero();
      for (std::size_t j = 0; j < S.size(); ++j) lambda[S[j]] = lambda_s[j];
      settled = lambda.maxCoeff() > 0;  // something is pressed, by the same set as before
      for (int i = 0; i < m; ++i) {
        const char now = lambda[i] > 0;
        settled = settled && now == active[i];
        active[i] = now;
      }
      x += -d0 + dx;
    }
    ++rep.iterations;
    const double f_prev = f;
    // Full Newton: the Jacobian comes with the residual. Modified Newton: the residual
    // alone, and a fresh Jacobian only when the held factorization stops contracting.
    jacobian_current = !settings_.reuse_factorization;
    f = evaluate(jacobian_current);
    if (stale && !(f <= f_prev)) {
      x = x_before, lambda = lambda_before, active = active_before, settled = settled_before;
      f = evaluate(true);
      jacobian_current = true;
      rep.residual_norms.push_back(f);
      continue;
    }
    if (may_backtrack && !(f < f_prev)) {
      // Halve the step (and move λ as far towards the LCP's reactions) while ||F|| does not
      // drop below its value before the step; keep the best point tried.
      const Eigen::VectorXd step = x - x_before, lambda_step = lambda - lambda_before;
      double best_f = std::isfinite(f) ? f : INFINITY, best_alpha = 1, alpha = 1;
      for (int k = 0; k < settings_.max_backtracks && !(best_f < f_prev); ++k) {
        alpha *= 0.5;
        x = x_before + alpha * step, lambda = lambda_before + alpha * lambda_step;
        const double fa = evaluate(false);
        ++rep.backtracks;
        if (fa < best_f) best_f = fa, best_alpha = alpha;
      }
      f = Fr.norm();
      if (best_alpha != alpha || jacobian_current) {  // at the best point, with J if full Newton wants it
        x = x_before + best_alpha * step, lambda = lambda_before + best_alpha * lambda_step;
        f = evaluate(jacobian_current);
      }
    }
    if (settings_.reuse_factorization && f > settings_.reuse_contraction * f_prev && f > target) {
      assemble(x, F, &J);
      jacobian_current = true;
    }
    rep.residual_norms.push_back(f);
  }
}

}  // namespace valvefsi::fem
