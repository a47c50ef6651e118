#include "fem/newton.hpp"

#ifdef VALVEFSI_HAVE_PETSC
#include "fem/petsc_solver.hpp"
#endif

#include "fem/lcp_ipopt.hpp"

#include <chrono>
#include "fem/solve_failure.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace valvefsi::fem {
namespace {

// One solve: the iterate, the residual and the constraints' state, with one member per step of
// the method (NewtonSolver::solve runs it).
class NewtonIteration {
 public:
  NewtonIteration(const NewtonSettings& s, SparseSolver& lu, std::uint64_t& factorized, Eigen::VectorXd& x, CscMatrix& J,
                  const AssembleFn& assemble, InequalityConstraints* c)
      : s_(s), lu_(lu), factorized_(factorized), x_(x), J_(J), assemble_(assemble), c_(c), m_(c ? c->size() : 0),
        F_(x.size()), lambda_(Eigen::VectorXd::Zero(m_)), active_(m_, 0) {}

  // Never throws for a failed solve: a fem::SolveFailure on the way ends it, as reported.
  NewtonReport run();

 private:
  void iterate();
  // F (and J when asked) at x, the constraints relinearised there; returns ||F − Gᵀλ||, the
  // residual of the constrained system, which is what the convergence test sees.
  double evaluate(bool with_jacobian);
  // The largest violation of the constraints at x (0 when all hold).
  double violation() const;
  double round_off_scale() const;
  // Converged when ||F|| <= limit and the constraints hold (the reactions are then kept).
  bool converged_below(double limit);
  // True when the solve is over (converged, diverged, out of iterations): rep_ says how.
  bool finished();
  // The factorization of a fresh J, with the gaps' curvature once the active set has settled;
  // false (rep_ says why) if it fails.
  bool factorize_jacobian();
  bool refactorize();
  // Takes the curvature added at this iterate out of J again (x, λ and the rows unchanged).
  void uncurve();
  double row_dot(int i, const Eigen::VectorXd& v) const;  // G_i · v
  Eigen::VectorXd solve_row(int i);                         // J⁻¹ G_iᵀ on the held factorization
  // W_ii > 0 for every contact with a force at the last iterate, on the held factorization.
  bool compliances_positive();
  enum class Step { Taken, Retry, Failed };
  // The step −d0 + the constraints' correction (the complementarity problem of the linearised
  // step), with λ and the active set updated.
  Step constrained_step(const Eigen::VectorXd& d0, bool stale);
  // Halves a step from x_before that did not reduce ||F|| (NewtonSettings::max_backtracks).
  void backtrack(const Eigen::VectorXd& x_before, const Eigen::VectorXd& lambda_before, double f_prev);
  void fail(const std::string& reason) { rep_.reason = reason, factorized_ = 0; }
  // x ← x − d0, or on a held factorization with acceleration_depth > 0 the Anderson mixture of
  // the last steps (the plain step where the mixture would violate a constraint).
  void take_step(const Eigen::VectorXd& d0, bool stale);
  void forget_steps() { dx_.clear(), df_.clear(), have_previous_ = false; }
  // Whether the held factorization, contracting by f_ / f_prev, still reaches the target in
  // fewer iterations than a fresh one costs (NewtonSettings::refactorization_cost).
  bool worth_keeping(double f_prev) const {
    if (!(s_.refactorization_cost > 0) || !(f_ < f_prev)) return false;
    const double needed = std::log(target_ / f_) / std::log(f_ / f_prev);
    return needed <= s_.refactorization_cost && rep_.iterations + needed <= s_.max_iterations;
  }

  const NewtonSettings& s_;
  SparseSolver& lu_;
  std::uint64_t& factorized_;  // the pattern of the factorization held, 0 = none
  Eigen::VectorXd& x_;
  CscMatrix& J_;
  const AssembleFn& assemble_;
  InequalityConstraints* c_;
  const int m_;
  NewtonReport rep_;
  Eigen::VectorXd F_, Fr_, lambda_;  // F, and F − Gᵀλ
  std::vector<char> active_;         // λ_i > 0 at the last iterate
  bool settled_ = false;             // and at the one before
  // The factorization held includes the gaps' curvature; and whether, in this solve, that
  // curvature has made a contact subproblem unsolvable (it is then left out).
  bool curved_ = false, curvature_failed_ = false;
  bool jacobian_current_ = false;
  double f0_ = 0, f_ = 0, target_ = 0;
  // Anderson's history on the factorization held: differences of iterates and of their steps.
  std::vector<Eigen::VectorXd> dx_, df_;
  Eigen::VectorXd x_previous_, f_previous_, plain_;  // plain_: the last step unmixed
  bool have_previous_ = false, accelerated_ = false;  // accelerated_: the last step was mixed
};

void NewtonIteration::take_step(const Eigen::VectorXd& d0, bool stale) {
  const int depth = s_.acceleration_depth;
  accelerated_ = false;
  if (depth <= 0) {
    x_ -= d0;
    return;
  }
  const Eigen::VectorXd f = -d0;  // the fixed-point residual of x ↦ x − M⁻¹F(x)
  if (have_previous_ && stale) {
    dx_.push_back(x_ - x_previous_), df_.push_back(f - f_previous_);
    if (static_cast<int>(dx_.size()) > depth) dx_.erase(dx_.begin()), df_.erase(df_.begin());
  }
  x_previous_ = x_, f_previous_ = f, have_previous_ = true;
  Eigen::VectorXd next = x_ + f;
  if (stale && !df_.empty()) {
    Eigen::MatrixXd A(f.size(), static_cast<Eigen::Index>(df_.size()));
    for (std::size_t j = 0; j < df_.size(); ++j) A.col(static_cast<Eigen::Index>(j)) = df_[j];
    const Eigen::VectorXd gamma = A.colPivHouseholderQr().solve(f);
    Eigen::VectorXd mixed = next;
    for (std::size_t j = 0; j < df_.size(); ++j) mixed -= gamma[static_cast<Eigen::Index>(j)] * (dx_[j] + df_[j]);
    bool feasible = mixed.allFinite();
    // Not where it violates a constraint the plain step meets, or violates it more.
    for (int i = 0; i < m_ && feasible; ++i) feasible = c_->value(i, mixed) >= std::min(0.0, c_->value(i, next));
    if (feasible) plain_ = std::move(next), next = std::move(mixed), accelerated_ = true;
    else dx_.clear(), df_.clear();
  }
  x_ = std::move(next);
}

double NewtonIteration::evaluate(bool with_jacobian) {
  assemble_(x_, F_, with_jacobian ? &J_ : nullptr);
  if (c_ && c_->relinearise) c_->relinearise(x_, *c_);
  Fr_ = F_;
  for (int i = 0; i < m_; ++i)
    for (const auto& [col, v] : c_->rows[i]) Fr_[col] -= v * lambda_[i];
  return Fr_.norm();
}

// ε ||(|J| |x|)||_2 with the last Jacobian assembled: what rounding leaves in F at x.
double NewtonIteration::round_off_scale() const {
  if (J_.size() != x_.size()) return 0.0;
  Eigen::VectorXd m = Eigen::VectorXd::Zero(x_.size());
  const auto& cp = J_.colptr();
  const auto& ri = J_.rowind();
  const auto& v = J_.values();
  for (int c = 0; c < J_.size(); ++c)
    for (int k = cp[c]; k < cp[c + 1]; ++k) m[ri[k]] += std::abs(v[k] * x_[c]);
  return std::numeric_limits<double>::epsilon() * m.norm();
}

double NewtonIteration::violation() const {
  double v = 0;
  for (int i = 0; i < m_; ++i) v = std::max(v, -c_->value(i, x_));
  return v;
}

bool NewtonIteration::converged_below(double limit) {
  if (!(f_ <= limit) || (m_ > 0 && violation() > c_->gap_tolerance)) return false;
  rep_.converged = true;
  if (c_) c_->lambda = lambda_;
  return true;
}

bool NewtonIteration::finished() {
  if (!std::isfinite(f_)) return fail("residual is not finite"), true;
  if (converged_below(target_)) return true;
  if (f_ > s_.divergence_factor * std::max(f0_, s_.atol))
    return fail("residual grew from " + std::to_string(f0_) + " to " + std::to_string(f_)), true;
  if (rep_.iterations >= s_.max_iterations) {
    // Only here, so that a step that meets the tolerance converges as it always has.
    const double round_off = round_off_scale();
    if (converged_below(round_off)) return rep_.round_off = round_off, true;
    char buf[200];
    std::snprintf(buf, sizeof buf, "no convergence in %d iterations (|F| = %.3e, target %.3e, round-off %.3e)",
                  rep_.iterations, f_, target_, round_off);
    return fail(buf), true;
  }
  return false;
}

double NewtonIteration::row_dot(int i, const Eigen::VectorXd& v) const {
  double w = 0;
  for (const auto& [col, val] : c_->rows[i]) w += val * v[col];
  return w;
}

Eigen::VectorXd NewtonIteration::solve_row(int i) {
  Eigen::VectorXd gi = Eigen::VectorXd::Zero(x_.size());
  for (const auto& [col, v] : c_->rows[i]) gi[col] = v;
  return Eigen::VectorXd(lu_.solve(gi));
}

bool NewtonIteration::compliances_positive() {
  for (int i = 0; i < m_; ++i)
    if (active_[i] && !(row_dot(i, solve_row(i)) > 0)) return false;
  return true;
}

void NewtonIteration::uncurve() {
  c_->curvature(x_, *c_, lambda_, [this](int r, int col, double v) { J_.add(r, col, v); });
  curved_ = false;
}

bool NewtonIteration::refactorize() {
  try {
    lu_.factorize(J_);
  } catch (const SolveFailure& e) {
    fail(e.what());
    return false;
  }
  factorized_ = J_.pattern_id();
  return true;
}

bool NewtonIteration::factorize_jacobian() {
  forget_steps();  // a new M: a new fixed-point map
  // Only once the active set has settled (the same at the last two iterates): with a set
  // still changing, the last reactions are the wrong ones to curve the matrix with.
  curved_ = m_ > 0 && c_->curvature && settled_ && !curvature_failed_;
  if (curved_) c_->curvature(x_, *c_, lambda_, [this](int r, int col, double v) { J_.add(r, col, -v); });
  if (!refactorize()) return false;
  // The curvature under large reactions can make the matrix indefinite along a pressed
  // contact's normal (its compliance W_ii = G_i J⁻¹ G_iᵀ ≤ 0). The complementarity problem
  // then picks the wrong one of its solutions (or has none): an active contact whose own
  // force would close it. Such a step is no SQP step; drop the curvature for the rest of this
  // solve. (Where the constrained equilibrium is stable, the matrix stays positive along the
  // contact's tangents, which the plain step also respects.)
  if (curved_ && !compliances_positive()) {
    curvature_failed_ = true;
    ++rep_.fresh_retries;
    uncurve();
    if (!refactorize()) return false;
  }
  return true;
}

// Gaps the unconstrained step would leave: only the constraints it would violate, S, enter
// W = G_S J⁻¹ G_Sᵀ (one back-substitution each); a constraint the corrected step then
// violates joins S, and the small problem is solved again. At the end every gap of the step
// holds, and those outside S carry no force, so this is the complementarity problem of all
// m constraints, at the cost of the active ones.
NewtonIteration::Step NewtonIteration::constrained_step(const Eigen::VectorXd& d0, bool stale) {
  Eigen::VectorXd g_hat(m_);
  for (int j = 0; j < m_; ++j) g_hat[j] = c_->value(j, x_ - d0);
  const double tol = 1e-13 * std::max(1.0, g_hat.cwiseAbs().maxCoeff());
  std::vector<int> S;
  for (int j = 0; j < m_; ++j)
    if (g_hat[j] < -tol) S.push_back(j);
  std::vector<Eigen::VectorXd> C;  // J⁻¹ G_jᵀ for j in S, in S's order
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(x_.size()), lambda_s;
  while (!S.empty()) {
    for (std::size_t k = C.size(); k < S.size(); ++k) C.push_back(solve_row(S[k]));
    const int s = static_cast<int>(S.size());
    Eigen::MatrixXd W(s, s);
    Eigen::VectorXd gs(s);
    for (int i = 0; i < s; ++i) {
      gs[i] = g_hat[S[i]];
      for (int j = 0; j < s; ++j) W(i, j) = row_dot(S[i], C[j]);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const LcpResult lcp = solve_lcp(W, gs);
    rep_.constraint_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!lcp.solved && (stale || curved_)) {
      // The matrix, not the iterate, may be at fault: a held factorization from another
      // iterate, or the curvature Σλ∇²g under reactions large enough to make a contact's
      // compliance W_ii negative (a compressed offset point on a beam). Solve this iteration
      // again on x's own Jacobian without the curvature: assembled afresh for a held
      // factorization, the curvature taken out of a curved one.
      curvature_failed_ = curvature_failed_ || curved_;
      if (stale) evaluate(true);
      else uncurve();
      jacobian_current_ = true;
      ++rep_.fresh_retries;
      return Step::Retry;
    }
    if (!lcp.solved) return fail("constraint subproblem: " + lcp.message), Step::Failed;
    lambda_s = lcp.lambda;
    dx.setZero();
    for (int j = 0; j < s; ++j) dx += lambda_s[j] * C[j];
    const std::size_t before = S.size();
    std::vector<char> in(m_, 0);
    for (int j : S) in[j] = 1;
    for (int i = 0; i < m_; ++i)
      if (!in[i] && g_hat[i] + row_dot(i, dx) < -tol) S.push_back(i);
    if (S.size() == before) break;
  }
  lambda_.setZero();
  for (std::size_t j = 0; j < S.size(); ++j) lambda_[S[j]] = lambda_s[j];
  settled_ = lambda_.maxCoeff() > 0;  // something is pressed, by the same set as before
  for (int i = 0; i < m_; ++i) {
    const char now = lambda_[i] > 0;
    settled_ = settled_ && now == active_[i];
    active_[i] = now;
  }
  if (S.empty()) {
    take_step(d0, stale);  // nothing pressed: the unconstrained step, accelerated as any
  } else {
    forget_steps();  // a reaction changes the map the history was of
    x_ += -d0 + dx;
  }
  return Step::Taken;
}

// Halves the step (and moves λ as far towards the LCP's reactions) while ||F|| does not drop
// below its value before the step; keeps the best point tried.
void NewtonIteration::backtrack(const Eigen::VectorXd& x_before, const Eigen::VectorXd& lambda_before, double f_prev) {
  const Eigen::VectorXd step = x_ - x_before, lambda_step = lambda_ - lambda_before;
  double best_f = std::isfinite(f_) ? f_ : INFINITY, best_alpha = 1, alpha = 1;
  for (int k = 0; k < s_.max_backtracks && !(best_f < f_prev); ++k) {
    alpha *= 0.5;
    x_ = x_before + alpha * step, lambda_ = lambda_before + alpha * lambda_step;
    const double fa = evaluate(false);
    ++rep_.backtracks;
    if (fa < best_f) best_f = fa, best_alpha = alpha;
  }
  f_ = Fr_.norm();
  if (best_alpha != alpha || jacobian_current_) {  // at the best point, with J if full Newton wants it
    x_ = x_before + best_alpha * step, lambda_ = lambda_before + best_alpha * lambda_step;
    f_ = evaluate(jacobian_current_);
  }
}

NewtonReport NewtonIteration::run() {
  try {
    iterate();
  } catch (const SolveFailure& e) {  // an element inverted at an iterate, a failed back-substitution
    fail(e.what());
  }
  return rep_;
}

void NewtonIteration::iterate() {
  // With a held factorization only the residual is needed; otherwise the Jacobian too.
  jacobian_current_ = !(s_.reuse_factorization && factorized_ == J_.pattern_id());
  f0_ = f_ = evaluate(jacobian_current_);
  rep_.residual_norms.push_back(f0_);
  target_ = std::max(s_.atol, s_.rtol * f0_);
  while (!finished()) {
    if (jacobian_current_ && !factorize_jacobian()) break;
    // A step on a held (stale) factorization that makes the residual grow is undone, and
    // taken again from the same iterate with a fresh Jacobian: the stale one may be far off
    // (a previous time step's), and judging divergence on its step would cut a good step.
    const bool stale = !jacobian_current_;
    const bool may_backtrack = !stale && s_.max_backtracks > 0;
    const Eigen::VectorXd x_before = stale || may_backtrack ? x_ : Eigen::VectorXd(), lambda_before = lambda_;
    const std::vector<char> active_before = active_;
    const bool settled_before = settled_;
    const Eigen::VectorXd d0 = lu_.solve(F_);  // the unconstrained step is −d0
    if (m_ == 0) {
      take_step(d0, stale);
    } else {
      const Step taken = constrained_step(d0, stale);
      if (taken == Step::Retry) continue;
      if (taken == Step::Failed) break;
    }
    ++rep_.iterations;
    const double f_prev = f_;
    // Full Newton: the Jacobian comes with the residual. Modified Newton: the residual alone,
    // and a fresh Jacobian only when the held factorization stops contracting.
    jacobian_current_ = !s_.reuse_factorization;
    f_ = evaluate(jacobian_current_);
    if (stale && accelerated_ && !(f_ <= f_prev)) {
      // Anderson's mixture minimises the linearised step, not ||F||: the plain step first.
      forget_steps();
      x_ = plain_;
      f_ = evaluate(false);
    }
    if (stale && !(f_ <= f_prev)) {
      forget_steps();
      x_ = x_before, lambda_ = lambda_before, active_ = active_before, settled_ = settled_before;
      f_ = evaluate(true);
      jacobian_current_ = true;
      rep_.residual_norms.push_back(f_);
      continue;
    }
    if (may_backtrack && !(f_ < f_prev)) backtrack(x_before, lambda_before, f_prev);
    if (s_.reuse_factorization && f_ > s_.reuse_contraction * f_prev && f_ > target_ && !worth_keeping(f_prev)) {
      assemble_(x_, F_, &J_);
      jacobian_current_ = true;
    }
    rep_.residual_norms.push_back(f_);
  }
}

}  // namespace

NewtonSolver::NewtonSolver(NewtonSettings settings) : settings_(std::move(settings)) {
  if (!settings_.petsc) {
    lu_ = std::make_unique<UmfpackLu>();
    return;
  }
#ifdef VALVEFSI_HAVE_PETSC
  lu_ = std::make_unique<PetscSolver>(settings_.petsc_options.empty()
                                          ? "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
                                          : settings_.petsc_options);
#else
  throw std::runtime_error("this build has no PETSc: the linear solver must be UMFPACK");
#endif
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, CscMatrix& J, const AssembleFn& assemble,
                                 InequalityConstraints* constraints) {
  return NewtonIteration(settings_, *lu_, factorized_pattern_, x, J, assemble, constraints).run();
}

}  // namespace valvefsi::fem
