#pragma once
// Shape-function values of one isoparametric Taylor–Hood cell at the points of a
// quadrature rule: the geometry is mapped with the same quadratic functions as the
// velocity, so curved boundary cells are integrated on the curved shape.

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"

#include <Eigen/LU>

#include <stdexcept>
#include <string>
#include <vector>

namespace valvefsi::fem {

template <class Cell>
class CellValues {
 public:
  static constexpr int dim = Cell::dim;
  static constexpr int nu = Cell::num_nodes;
  static constexpr int np = Cell::num_vertices;
  using Coords = Eigen::Matrix<double, nu, dim>;  // row a = node a

  explicit CellValues(int degree) : rule_(triangle_rule(degree)) {
    const int nq = static_cast<int>(rule_.size());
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
    for (int q = 0; q < num_points(); ++q) {
      const Eigen::Matrix<double, dim, dim> J = X.transpose() * ref_grad_[q];  // ∂x/∂ξ
      const double det = J.determinant();
      if (!(det > 0)) return false;
      grad_[q] = ref_grad_[q] * J.inverse();  // row a = ∇x N_a
      x_[q] = X.transpose() * ref_n_[q];
      jxw_[q] = det * rule_[q].weight;
    }
    return true;
  }

  int num_points() const { return static_cast<int>(rule_.size()); }
  const typename Cell::Values& n(int q) const { return ref_n_[q]; }
  const typename Cell::Gradients& grad(int q) const { return grad_[q]; }
  const typename Cell::VertexValues& psi(int q) const { return ref_p_[q]; }
  const typename Cell::Point& x(int q) const { return x_[q]; }
  double jxw(int q) const { return jxw_[q]; }

 private:
  const std::vector<QuadraturePoint>& rule_;
  std::vector<typename Cell::Values> ref_n_;
  std::vector<typename Cell::Gradients> ref_grad_;
  std::vector<typename Cell::VertexValues> ref_p_;
  std::vector<typename Cell::Gradients> grad_;
  std::vector<typename Cell::Point> x_;
  std::vector<double> jxw_;
};

}  // namespace valvefsi::fem
