#include "fem/lcp_ipopt.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace valvefsi::fem {
namespace {

using namespace Ipopt;

// min λᵀ(ĝ + Wλ)  s.t.  λ ≥ 0,  ĝ + Wλ ≥ 0   (dense: m is the number of contacts).
class ComplementarityNlp : public TNLP {
 public:
  ComplementarityNlp(const Eigen::MatrixXd& W, const Eigen::VectorXd& g) : W_(W), g_(g), m_(int(g.size())) {}
  Eigen::VectorXd lambda;
  bool ok = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = m_, m = m_, nnz_jac = m_ * m_, nnz_h = m_ * (m_ + 1) / 2, style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) xl[i] = 0, xu[i] = 2e19;
    for (Index i = 0; i < m; ++i) gl[i] = 0, gu[i] = 2e19;
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    // Start from the diagonal estimate λ_i = max(0, −ĝ_i / W_ii); Ipopt pushes it inside.
    // A W_ii ≤ 0 gives no estimate (dividing by a floor would start Ipopt at 1e290 and
    // overflow its objective): start that force at 0.
    for (Index i = 0; i < n; ++i) x[i] = W_(i, i) > 0 ? std::max(0.0, -g_[i] / W_(i, i)) : 0.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> l(x, m_);
    f = l.dot(g_ + W_ * l);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* gf) override {
    const Eigen::Map<const Eigen::VectorXd> l(x, m_);
    Eigen::Map<Eigen::VectorXd>(gf, m_) = g_ + (W_ + W_.transpose()) * l;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* c) override {
    const Eigen::Map<const Eigen::VectorXd> l(x, m_);
    Eigen::Map<Eigen::VectorXd>(c, m_) = g_ + W_ * l;
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* r, Index* c, Number* v) override {
    int k = 0;
    for (int i = 0; i < m_; ++i)
      for (int j = 0; j < m_; ++j, ++k) {
        if (v) v[k] = W_(i, j);
        else r[k] = i, c[k] = j;
      }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number s, Index, const Number*, bool, Index, Index* r, Index* c,
              Number* v) override {
    int k = 0;
    for (int i = 0; i < m_; ++i)
      for (int j = 0; j <= i; ++j, ++k) {
        if (v) v[k] = s * (W_(i, j) + W_(j, i));
        else r[k] = i, c[k] = j;
      }
    return true;
  }
  void finalize_solution(SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const IpoptData*, IpoptCalculatedQuantities*) override {
    lambda = Eigen::Map<const Eigen::VectorXd>(x, m_);
    ok = status == SUCCESS || status == STOP_AT_ACCEPTABLE_POINT;
  }

 private:
  Eigen::MatrixXd W_;
  Eigen::VectorXd g_;
  int m_;
};

// The LCP's solution on a given active set A (λ_A = −W_AA⁻¹ ĝ_A, the rest 0), if it is one:
// λ ≥ 0 and every gap ≥ −tol.
bool solve_on(const Eigen::MatrixXd& W, const Eigen::VectorXd& g, const std::vector<int>& A, double ltol, double gtol,
              Eigen::VectorXd& lambda) {
  const int a = static_cast<int>(A.size()), m = static_cast<int>(g.size());
  lambda = Eigen::VectorXd::Zero(m);
  if (a > 0) {
    Eigen::MatrixXd Waa(a, a);
    Eigen::VectorXd ga(a);
    for (int i = 0; i < a; ++i) {
      ga[i] = g[A[i]];
      for (int j = 0; j < a; ++j) Waa(i, j) = W(A[i], A[j]);
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(Waa);
    if (!lu.isInvertible()) return false;
    const Eigen::VectorXd la = lu.solve(-ga);
    for (int i = 0; i < a; ++i) {
      if (!(la[i] >= -ltol)) return false;
      lambda[A[i]] = std::max(la[i], 0.0);
    }
  }
  return ((g + W * lambda).array() >= -gtol).all();
}

// When W has a small rank r (many contacts through few freedoms: the points of two rigid
// leaflets' faces, all moved by two angles), the LCP has a basic solution whose active set
// has at most r members with W_AA invertible (as a linear program has a basic feasible
// point). Enumerating those sets finds it where Ipopt struggles with the degenerate problem.
// False if the rank is too large to enumerate, or no set works.
bool solve_by_basic_sets(const Eigen::MatrixXd& W, const Eigen::VectorXd& g, double ltol, double gtol,
                         Eigen::VectorXd& lambda) {
  const int m = static_cast<int>(g.size());
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(W);
  cod.setThreshold(1e-10);
  const int r = static_cast<int>(cod.rank());
  double sets = 0, term = 1;
  for (int k = 1; k <= r; ++k) term *= double(m - k + 1) / k, sets += term;
  if (r > 4 || sets > 2e5) return false;
  std::vector<int> A;
  // All subsets of size k of {0..m−1}, smallest sizes first.
  std::function<bool(int, int)> grow = [&](int from, int k) {
    if (int(A.size()) == k) return solve_on(W, g, A, ltol, gtol, lambda);
    for (int i = from; i < m; ++i) {
      A.push_back(i);
      if (grow(i + 1, k)) return true;
      A.pop_back();
    }
    return false;
  };
  for (int k = 1; k <= r; ++k)
    if (grow(0, k)) return true;
  return false;
}

}  // namespace

LcpResult solve_lcp_by_basic_sets(const Eigen::MatrixXd& W, const Eigen::VectorXd& g_hat) {
  LcpResult r;
  const double gtol = 1e-12 * std::max(1.0, g_hat.cwiseAbs().maxCoeff());
  const double wmax = W.cwiseAbs().maxCoeff();  // λ's natural scale is |ĝ| / |W|
  const double ltol = 1e-9 * (wmax > 0 ? g_hat.cwiseAbs().maxCoeff() / wmax : 1.0);
  if (solve_by_basic_sets(W, g_hat, ltol, gtol, r.lambda)) {
    r.gap = g_hat + W * r.lambda, r.solved = r.basic_set = true;
  } else {
    r.message = "no active set of at most rank(W) contacts solves the contact problem";
  }
  return r;
}

bool lcp_available() { return true; }

LcpResult solve_lcp(const Eigen::MatrixXd& W, const Eigen::VectorXd& g_hat) {
  LcpResult r;
  const int m = static_cast<int>(g_hat.size());
  r.lambda = Eigen::VectorXd::Zero(m);
  r.gap = g_hat;
  if (m == 0 || (g_hat.array() >= 0).all()) {  // nothing in contact: λ = 0 is the solution
    r.solved = true;
    return r;
  }
  SmartPtr<ComplementarityNlp> nlp = new ComplementarityNlp(W, g_hat);
  SmartPtr<IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetIntegerValue("max_iter", 200);
  if (app->Initialize() != Solve_Succeeded) {
    r.message = "Ipopt failed to initialise";
    return r;
  }
  const ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  if (IsValid(app->Statistics())) r.ipopt_iterations = app->Statistics()->IterationCount();
  const double gscale = std::max(1.0, g_hat.cwiseAbs().maxCoeff()), gtol = 1e-12 * gscale;
  auto by_basic_sets = [&](const std::string& why) {
    LcpResult b = solve_lcp_by_basic_sets(W, g_hat);
    b.ipopt_iterations = r.ipopt_iterations;
    if (!b.solved) b.message = why;
    return b;
  };
  if (!nlp->ok) {
    // A contact whose own compliance is not positive is closed further by its own force:
    // the linearised coupled system is unstable there, and no force can open it.
    for (int i = 0; i < m; ++i)
      if (g_hat[i] < 0 && !(W(i, i) > 0)) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "contact %d is not opened by its own force (W_ii = %.3e <= 0, gap %.3e m): the linearised "
                      "step is unstable at this iterate",
                      i, W(i, i), g_hat[i]);
        return by_basic_sets(buf);
      }
    return by_basic_sets("Ipopt did not solve the contact problem (status " + std::to_string(int(st)) + ")");
  }
  // Polish: solve W_AA λ_A = −ĝ_A exactly on an active set A, starting from Ipopt's
  // (contacts with a force above its tolerance, or a closed gap), and pivot one index at a
  // time (drop the most negative force, or add the most violated gap) until λ ≥ 0 and
  // ĝ + Wλ ≥ 0 hold to round-off. Ipopt's own answer meets the gaps only to its constraint
  // tolerance, and a Newton step built on it would leave that much penetration.
  const double scale = std::max(1.0, nlp->lambda.cwiseAbs().maxCoeff());
  const Eigen::VectorXd ipopt_gap = g_hat + W * nlp->lambda;
  std::vector<char> in(m, 0);
  for (int i = 0; i < m; ++i) in[i] = nlp->lambda[i] > 1e-9 * scale || ipopt_gap[i] < 1e-9 * scale;
  bool polished = false;
  for (int pivot = 0; pivot < 4 * m + 10 && !polished; ++pivot) {
    std::vector<int> active;
    for (int i = 0; i < m; ++i)
      if (in[i]) active.push_back(i);
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
    if (!active.empty()) {
      const int a = static_cast<int>(active.size());
      Eigen::MatrixXd Waa(a, a);
      Eigen::VectorXd ga(a);
      for (int i = 0; i < a; ++i) {
        ga[i] = g_hat[active[i]];
        for (int j = 0; j < a; ++j) Waa(i, j) = W(active[i], active[j]);
      }
      const Eigen::VectorXd la = Waa.completeOrthogonalDecomposition().solve(-ga);
      for (int i = 0; i < a; ++i) lambda[active[i]] = la[i];
    }
    const Eigen::VectorXd gap = g_hat + W * lambda;
    // A singular W_AA (more active contacts than the bodies have freedoms: two points of a
    // leaflet's edge on one housing segment) with gaps it cannot close together has no exact
    // solution on A, and the least-squares λ leaves some of A open and others penetrated.
    // Such an A is wrong: drop its most open member and solve again.
    int open = -1;
    for (int i = 0; i < m; ++i)
      if (in[i] && std::abs(gap[i]) > gtol && (open < 0 || gap[i] > gap[open])) open = i;
    if (open >= 0) {
      in[open] = 0;
      continue;
    }
    int worst = -1;
    double worst_v = 0;
    for (int i = 0; i < m; ++i) {
      const double v = in[i] ? -lambda[i] / scale : -gap[i] / gscale;
      const bool bad = in[i] ? lambda[i] < -1e-12 * scale : gap[i] < -gtol;
      if (bad && v > worst_v) worst = i, worst_v = v;
    }
    if (worst < 0) {
      r.lambda = lambda.cwiseMax(0.0);
      r.gap = g_hat + W * r.lambda;
      polished = true;
    } else {
      in[worst] = !in[worst];
    }
  }
  if (!polished) {  // Ipopt's answer meets the gaps only to its tolerance
    r.lambda = nlp->lambda.cwiseMax(0.0);
    r.gap = g_hat + W * r.lambda;
    if ((r.gap.array() < -gtol).any())
      return by_basic_sets("the contact problem is degenerate and its active set was not found");
  }
  r.solved = true;
  return r;
}

}  // namespace valvefsi::fem
