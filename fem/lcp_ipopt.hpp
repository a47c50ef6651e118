#pragma once
// The small linear complementarity problem of contact and stops inside a Newton step:
//   find λ ≥ 0 with  ĝ + W λ ≥ 0  and  λᵀ (ĝ + W λ) = 0,
// where ĝ are the gaps the unconstrained step would leave and W = G J⁻¹ Gᵀ maps contact
// forces to gap changes. W is not symmetric in general (the fluid Jacobian is not), so
// this is posed as a complementarity problem, not a symmetric QP: Ipopt (C++ TNLP, exact
// derivatives) minimises the complementarity product λᵀ(ĝ + Wλ) ≥ 0 over the feasible
// set, whose minimum 0 is attained exactly at the LCP's solutions. The result is then
// polished on its active set A (solve W_AA λ_A = −ĝ_A exactly), so active gaps close to
// round-off rather than to Ipopt's tolerance. Should Ipopt or the polish fail, which happens
// when W is rank-deficient (more contacts than the freedoms that move them), the active set
// is found by enumerating the basic ones of at most rank(W) members.

#include <Eigen/Core>

#include <string>

namespace valvefsi::fem {

struct LcpResult {
  bool solved = false;
  Eigen::VectorXd lambda;     // contact forces/moments, ≥ 0
  Eigen::VectorXd gap;        // ĝ + W λ, ≥ 0
  int ipopt_iterations = 0;
  bool basic_set = false;     // found by enumerating small active sets (Ipopt failed on a degenerate W)
  std::string message;        // why not solved
};

LcpResult solve_lcp(const Eigen::MatrixXd& W, const Eigen::VectorXd& g_hat);
// Whether solve_lcp is this program's (false in valvefsi-mpi: fem/lcp_none.cpp).
bool lcp_available();
// The fallback alone: the basic active sets of at most rank(W) members (rank ≤ 4).
LcpResult solve_lcp_by_basic_sets(const Eigen::MatrixXd& W, const Eigen::VectorXd& g_hat);

}  // namespace valvefsi::fem
