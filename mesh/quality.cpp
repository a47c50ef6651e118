#include "mesh/quality.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace valvefsi::mesh {

namespace {
// Where det J is sampled: the 6 nodes, then the 3 points of the degree-2 rule. det J of a
// P2 map is itself quadratic, so these 9 points see a sign change inside all but freak cells.
constexpr double kSamples[9][2] = {{0, 0},         {1, 0},         {0, 1},
                                   {0.5, 0},       {0.5, 0.5},     {0, 0.5},
                                   {1. / 6, 1. / 6}, {2. / 3, 1. / 6}, {1. / 6, 2. / 3}};
}  // namespace

double p2_jacobian_det(const std::array<Eigen::Vector2d, 6>& x, double xi, double eta) {
  const double l0 = 1 - xi - eta, l1 = xi, l2 = eta;  // barycentric coordinates
  // d N_k / d xi and d N_k / d eta for N = l0(2l0-1), l1(2l1-1), l2(2l2-1), 4l0l1, 4l1l2, 4l2l0.
  const double dxi[6] = {1 - 4 * l0, 4 * l1 - 1, 0, 4 * (l0 - l1), 4 * l2, -4 * l2};
  const double deta[6] = {1 - 4 * l0, 0, 4 * l2 - 1, -4 * l1, 4 * l1, 4 * (l0 - l2)};
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  for (int k = 0; k < 6; ++k) {
    a += dxi[k] * x[k];
    b += deta[k] * x[k];
  }
  return a.x() * b.y() - a.y() * b.x();
}

std::array<Eigen::Vector2d, 6> cell_nodes(const Mesh& m, int c) {
  std::array<Eigen::Vector2d, 6> x;
  for (int k = 0; k < 6; ++k) x[k] = m.nodes[m.cells[c][k]];
  return x;
}

double min_scaled_jacobian(const Mesh& m) {
  double worst = std::numeric_limits<double>::infinity();
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto x = cell_nodes(m, c);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : kSamples) {
      const double d = p2_jacobian_det(x, p[0], p[1]);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    worst = std::min(worst, hi > 0 ? lo / hi : -1.0);
  }
  return worst;
}

std::vector<double> cell_quality(const Mesh& m) {
  std::vector<double> q(m.cells.size());
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto& v = m.cells[c];
    const double a = (m.nodes[v[1]] - m.nodes[v[2]]).norm();
    const double b = (m.nodes[v[2]] - m.nodes[v[0]]).norm();
    const double d = (m.nodes[v[0]] - m.nodes[v[1]]).norm();
    // r_in = 2A / (a+b+d), r_circ = abd / (4A), so 2 r_in / r_circ = 16 A^2 / (abd (a+b+d)),
    // with 16 A^2 from Heron's formula (no sign, no cancellation for sane triangles).
    const double s = a + b + d;
    const double area16 = s * (-a + b + d) * (a - b + d) * (a + b - d);
    q[c] = a * b * d > 0 ? std::max(0.0, area16) / (a * b * d * s) : 0.0;
  }
  return q;
}

void check_cells(const Mesh& m, const std::string& what) {
  for (int c = 0; c < m.num_cells(); ++c) {
    const auto x = cell_nodes(m, c);
    for (const auto& p : kSamples) {
      const double d = p2_jacobian_det(x, p[0], p[1]);
      if (!(d > 0)) {  // also catches NaN from broken coordinates
        std::ostringstream os;
        os << what << ": cell " << c << " is inverted (det J = " << d << " at xi=" << p[0]
           << ", eta=" << p[1] << ")";
        throw InvertedCellError(os.str());
      }
    }
  }
}

}  // namespace valvefsi::mesh
