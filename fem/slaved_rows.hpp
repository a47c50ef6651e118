#pragma once
// Unknowns slaved to others, in the spirit of deal.II's AffineConstraints: a group of rows
// (the velocity components of one node on a moving body's surface) whose unknowns take given
// values u_r = g_r, and whose equations are not dropped but distributed to master unknowns
// (the body's coordinates): master m receives Σ_r w_mr R_r, with w_mr = ∂u_r/∂q̇_m the
// virtual velocity of the node per unit rate of the master. For a rigid body this is the
// consistent (volume-form) reaction: the fluid's force and moment enter the body's equation
// exactly, with no stress recovery. The slaved rows then become u_r − g_r = 0.
//
// apply() acts on a residual and Jacobian summed from the models (fem::ResidualModel): it
// condenses first (every group into its masters, in the order the groups were added), then
// replaces the slaved rows. The values g and the weights depend on the configuration (the
// node positions, the body's rate): a problem rebuilds them before each assembly.

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace valvefsi::fem {

class SlavedRows {
 public:
  using Weights = Eigen::Vector2d;  // one weight per row of a group
  void clear() { groups_.clear(); }
  // Rows `rows` take the values `values`; their residual goes to each master m with the
  // weights w (w[c] for row c).
  void add(std::array<int, 2> rows, const Eigen::Vector2d& values, std::vector<std::pair<int, Weights>> masters) {
    groups_.push_back({rows, values, std::move(masters)});
  }
  // F[m] += Σ_c w_c F[r_c] and J's row m += Σ_c w_c J's row r_c for every master; then each
  // slaved row's residual becomes x_r − g_r and its Jacobian row the identity (J may be null).
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) const;
  std::size_t groups() const { return groups_.size(); }

 private:
  struct Group {
    std::array<int, 2> rows;
    Eigen::Vector2d values;
    std::vector<std::pair<int, Weights>> masters;
  };
  std::vector<Group> groups_;
};

}  // namespace valvefsi::fem
