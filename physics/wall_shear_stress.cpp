#include "physics/wall_shear_stress.hpp"

#include "fem/lagrange_triangle.hpp"

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace valvefsi::physics {
namespace {
constexpr int kEdge[3][2] = {{0, 1}, {1, 2}, {2, 0}};

// Reference point at parameter t ∈ [0, 1] along local edge e, from its first vertex.
Eigen::Vector2d on_edge(int e, double t) {
  if (e == 0) return {t, 0};
  if (e == 1) return {1 - t, t};
  return {0, 1 - t};
}
}  // namespace

WallShearStress::WallShearStress(const TaylorHoodSpace& space, const std::string& group, double viscosity)
    : space_(space), mu_(viscosity) {
  const auto& m = space.mesh();
  std::map<std::pair<int, int>, std::pair<int, int>> cell_of;  // sorted vertex pair -> (cell, local edge)
  for (int c = 0; c < m.num_cells(); ++c)
    for (int e = 0; e < 3; ++e) {
      const int a = m.cells[c][kEdge[e][0]], b = m.cells[c][kEdge[e][1]];
      cell_of[{std::min(a, b), std::max(a, b)}] = {c, e};
    }
  const int tag = m.tag(group);
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facet_group[f] != tag) continue;
    const int a = m.facets[f][0], b = m.facets[f][1];
    const auto it = cell_of.find({std::min(a, b), std::max(a, b)});
    if (it == cell_of.end()) throw std::runtime_error("WallShearStress: a facet of " + group + " bounds no cell");
    const auto [c, e] = it->second;
    edges_.push_back({c, e, m.cells[c][kEdge[e][0]] != a});
  }
}

std::vector<ShearSample> WallShearStress::samples(const Eigen::VectorXd& x, const FaceClassifier& classify) const {
  using P2 = fem::P2Triangle;
  const auto& m = space_.mesh();
  static const double gt[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)};
  static const double gw[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  std::vector<ShearSample> out;
  for (const auto& E : edges_) {
    Eigen::Matrix<double, 6, 2> X, U;
    for (int a = 0; a < 6; ++a) {
      const int node = m.cells[E.cell][a];
      X.row(a) = m.nodes[node].transpose();
      U.row(a) << x[space_.velocity(node, 0)], x[space_.velocity(node, 1)];
    }
    for (int q = 0; q < 3; ++q) {
      const Eigen::Vector2d xi = on_edge(E.local, gt[q]);
      const auto G = P2::gradients(xi);                         // ∇ξ N
      const Eigen::Matrix2d J = X.transpose() * G;               // ∂x/∂ξ
      const Eigen::Matrix<double, 6, 2> gx = G * J.inverse();    // ∇x N
      const Eigen::Matrix2d grad = U.transpose() * gx;           // ∂u_i/∂x_j
      // Edge tangent dx/dt (t along the local edge) and normal.
      Eigen::Vector2d dxi;
      if (E.local == 0) dxi = {1, 0};
      else if (E.local == 1) dxi = {-1, 1};
      else dxi = {0, -1};
      const Eigen::Vector2d tangent = J * dxi;
      const double length = tangent.norm();
      const Eigen::Vector2d t = tangent / length, n(t[1], -t[0]);
      const Eigen::Vector2d tau = mu_ * (grad + grad.transpose()) * n;
      const Eigen::Vector2d shear = tau - tau.dot(n) * n;
      ShearSample s;
      s.x = X.transpose() * P2::values(xi);
      s.where = classify(s.x);
      s.wss = shear.norm();
      s.weight = gw[q] * length;
      out.push_back(s);
    }
  }
  return out;
}

FaceClassifier segment_chain_faces(std::vector<Eigen::Vector2d> joints, double thickness) {
  return [joints = std::move(joints), t = thickness](const Eigen::Vector2d& x) {
    FacePoint best;
    double score = std::numeric_limits<double>::infinity(), along = 0;
    if ((x - joints.front()).norm() < 0.6 * t) return best;  // the root disc
    for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
      const Eigen::Vector2d a = joints[i], ab = joints[i + 1] - a;
      const double len = ab.norm();
      const Eigen::Vector2d d = ab / len, n(-d[1], d[0]);
      const double s = (x - a).dot(d), off = (x - a).dot(n);
      const bool last = i + 2 == joints.size();
      if (s >= -1e-9 * len && s <= len * (1 + 1e-9) && std::abs(std::abs(off) - t / 2) < score) {
        score = std::abs(std::abs(off) - t / 2);
        // The tip edge: at the end of the last segment, across the thickness.
        const bool tip = last && s > len - 1e-9 * len && std::abs(off) < t / 2 - 1e-9 * t;
        best = {tip ? LeafletFace::Neither : off > 0 ? LeafletFace::Aortic : LeafletFace::Ventricular, along + s};
      }
      along += len;
    }
    if (score > 1e-6 * t) best.face = LeafletFace::Neither;  // not on a face
    return best;
  };
}

LeafletShear WallShearStress::summarise(const std::vector<ShearSample>& samples) {
  LeafletShear r;
  for (const auto& s : samples) {
    if (s.where.face == LeafletFace::Neither) continue;
    FaceShear& f = s.where.face == LeafletFace::Ventricular ? r.ventricular : r.aortic;
    f.average += s.wss * s.weight;
    f.length += s.weight;
    f.maximum = std::max(f.maximum, s.wss);
  }
  for (FaceShear* f : {&r.ventricular, &r.aortic})
    if (f->length > 0) f->average /= f->length;
  return r;
}

}  // namespace valvefsi::physics
