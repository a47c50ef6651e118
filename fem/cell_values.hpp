#pragma once
// Shape-function values of one isoparametric Taylor–Hood cell at the points of a
// quadrature rule: the geometry is mapped with the same quadratic functions as the
// velocity, so curved boundary cells are integrated on the curved shape.

#include "fem/lagrange_tetrahedron.hpp"
#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"
#include "fem/tetrahedron_quadrature.hpp"

#include <Eigen/LU>

#include <array>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <vector>

namespace valvefsi::fem {

// The quadrature rule of a cell's reference simplex: a triangle's or a tetrahedron's.
template <int dim>
const auto& simplex_rule(int degree) {
  if constexpr (dim == 2)
    return triangle_rule(degree);
  else
    return tetrahedron_rule(degree);
}

template <class Cell>
class CellValues {
 public:
  static constexpr int dim = Cell::dim;
  static constexpr int nu = Cell::num_nodes;
  static constexpr int np = Cell::num_vertices;
  using Coords = Eigen::Matrix<double, nu, dim>;  // row a = node a

  // With second_derivatives, reinit also maps the Laplacians of the shape functions and the
  // pressure functions' gradients (what a strong residual needs: SUPG).
  explicit CellValues(int degree, bool second_derivatives = false)
      : rule_(simplex_rule<dim>(degree)), second_(second_derivatives) {
    const int nq = static_cast<int>(rule_.size());
    if (second_) lap_.resize(nq), grad_psi_.resize(nq);
    ref_n_.resize(nq);
    ref_grad_.resize(nq);
    ref_p_.resize(nq);
    grad_.resize(nq);
    x_.resize(nq);
    jxw_.resize(nq);
    for (int q = 0; q < nq; ++q) {
      ref_n_[q] = Cell::values(rule_[q].xi);
      ref_grad_[q] = Cell::gradients(rule_[q].xi);
      ref_p_[q] = Cell::vertex_values(rule_[q].xi);
    }
  }

  // Maps to the cell with node coordinates X. Returns false if det J ≤ 0 at some point
  // (an inverted or degenerate cell); the caller decides how to report it.
  bool reinit(const Coords& X) {
    // The map's curvature H_ξ x_m = Σ_b X_bm H_ξ N_b: the reference Hessians are constant, so
    // it is one per cell (zero on a straight-sided cell).
    std::array<Eigen::Matrix<double, dim, dim>, dim> Hx;
    if (second_)
      for (int m = 0; m < dim; ++m) {
        Hx[m].setZero();
        for (int b = 0; b < nu; ++b) Hx[m] += X(b, m) * Cell::hessians()[b];
      }
    for (int q = 0; q < num_points(); ++q) {
      const Eigen::Matrix<double, dim, dim> J = X.transpose() * ref_grad_[q];  // ∂x/∂ξ
      const double det = J.determinant();
      if (!(det > 0)) return false;
      grad_[q] = ref_grad_[q] * J.inverse();  // row a = ∇x N_a
      x_[q] = X.transpose() * ref_n_[q];
      jxw_[q] = det * rule_[q].weight;
      if (second_) {
        // Isoparametric second derivatives: with K = ∂ξ/∂x, the Hessian of N_a in x is
        // Kᵀ (H_ξ N_a − Σ_m ∂N_a/∂x_m H_ξ x_m) K.
        const Eigen::Matrix<double, dim, dim> K = J.inverse();
        const auto& H = Cell::hessians();
        for (int a = 0; a < nu; ++a) {
          Eigen::Matrix<double, dim, dim> M = H[a];
          for (int m = 0; m < dim; ++m) M -= grad_[q](a, m) * Hx[m];
          lap_[q][a] = (K.transpose() * M * K).trace();
        }
        grad_psi_[q] = Cell::vertex_gradients() * K;
      }
    }
    return true;
  }

  int num_points() const { return static_cast<int>(rule_.size()); }
  const typename Cell::Values& n(int q) const { return ref_n_[q]; }
  const typename Cell::Gradients& grad(int q) const { return grad_[q]; }
  const typename Cell::VertexValues& psi(int q) const { return ref_p_[q]; }
  const typename Cell::Point& x(int q) const { return x_[q]; }
  double jxw(int q) const { return jxw_[q]; }
  // Only with second_derivatives: ΔN_a, and row b = ∇ψ_b of the linear (pressure) functions.
  const typename Cell::Values& laplacian(int q) const { return lap_[q]; }
  const typename Cell::VertexGradients& grad_psi(int q) const { return grad_psi_[q]; }

 private:
  const std::remove_cvref_t<decltype(simplex_rule<dim>(1))>& rule_;
  std::vector<typename Cell::Values> ref_n_;
  std::vector<typename Cell::Gradients> ref_grad_;
  std::vector<typename Cell::VertexValues> ref_p_;
  std::vector<typename Cell::Gradients> grad_;
  std::vector<typename Cell::Point> x_;
  std::vector<double> jxw_;
  bool second_ = false;
  std::vector<typename Cell::Values> lap_;
  std::vector<typename Cell::VertexGradients> grad_psi_;
};

}  // namespace valvefsi::fem
