#include "mesh/mesh_motion.hpp"

#include "fem/cell_values.hpp"
#include "fem/lagrange_triangle.hpp"
#include "mesh/quality.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace valvefsi::mesh {

namespace {
using Cell = fem::P2Triangle;
using Coords = fem::CellValues<Cell>::Coords;

Coords cell_coords(const Mesh& m, int c) {
  Coords X;
  for (int a = 0; a < 6; ++a) X.row(a) = m.nodes[m.cells[c][a]].transpose();
  return X;
}
}  // namespace

MeshMotion::MeshMotion(const Mesh& reference, const std::vector<std::string>& moving_groups,
                       MeshMotionOptions options)
    : ref_(reference), opt_(options), lu_(std::make_unique<fem::UmfpackLu>()) {
  if (!(opt_.stiffening >= 0) || !std::isfinite(opt_.stiffening))
    throw std::invalid_argument("MeshMotion: stiffening exponent must be >= 0");
  if (opt_.model == MotionModel::kElasticity && !(opt_.poisson_ratio >= 0 && opt_.poisson_ratio < 0.5))
    throw std::invalid_argument("MeshMotion: Poisson ratio must be in [0, 0.5)");
  if (moving_groups.empty()) throw std::invalid_argument("MeshMotion: no moving boundary group");
  for (const auto& g : moving_groups) moving_tags_.push_back(ref_.tag(g));  // throws if absent

  const int n = ref_.num_nodes();
  is_moving_.assign(n, 0);
  std::vector<char> on_boundary(n, 0);
  for (std::size_t f = 0; f < ref_.facets.size(); ++f) {
    const bool mv = std::find(moving_tags_.begin(), moving_tags_.end(), ref_.facet_group[f]) !=
                    moving_tags_.end();
    for (int v : ref_.facets[f]) {
      on_boundary[v] = 1;
      if (mv) is_moving_[v] = 1;  // a node shared with a fixed group moves
    }
  }
  for (int i = 0; i < n; ++i) {
    if (is_moving_[i]) moving_.push_back(i);
    else if (on_boundary[i]) fixed_.push_back(i);
  }
  assemble();
}

MeshMotion::~MeshMotion() = default;

void MeshMotion::assemble() {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = ref_.num_nodes(), nc = ref_.num_cells();
  const bool elastic = opt_.model == MotionModel::kElasticity;
  const int bs = elastic ? 2 : 1;
  fem::CellValues<Cell> cv(opt_.quadrature_degree);

  // Reference areas and stiffness.
  std::vector<double> area(nc);
  double amin = std::numeric_limits<double>::infinity();
  for (int c = 0; c < nc; ++c) {
    if (!cv.reinit(cell_coords(ref_, c))) {
      std::ostringstream os;
      os << "MeshMotion: reference cell " << c << " is inverted or degenerate";
      throw std::runtime_error(os.str());
    }
    double a = 0;
    for (int q = 0; q < cv.num_points(); ++q) a += cv.jxw(q);
    area[c] = a;
    amin = std::min(amin, a);
  }
  stiffness_.resize(nc);
  for (int c = 0; c < nc; ++c)
    stiffness_[c] = opt_.stiffening == 0 ? 1.0 : std::pow(amin / area[c], opt_.stiffening);

  // Pattern.
  std::vector<std::vector<int>> groups(nc);
  std::vector<int> dofs(6 * bs);
  for (int c = 0; c < nc; ++c) {
    for (int a = 0; a < 6; ++a)
      for (int k = 0; k < bs; ++k) dofs[bs * a + k] = bs * ref_.cells[c][a] + k;
    groups[c] = dofs;
  }
  A_ = fem::CscMatrix::from_couplings(bs * n, groups);
  groups.clear();

  // Values.
  const double mu = 1.0;
  const double lambda = elastic ? 2 * mu * opt_.poisson_ratio / (1 - 2 * opt_.poisson_ratio) : 0.0;
  Eigen::Matrix<double, 6, 6> KL;
  Eigen::Matrix<double, 12, 12> KE;
  for (int c = 0; c < nc; ++c) {
    cv.reinit(cell_coords(ref_, c));
    const double k = stiffness_[c];
    for (int a = 0; a < 6; ++a)
      for (int kk = 0; kk < bs; ++kk) dofs[bs * a + kk] = bs * ref_.cells[c][a] + kk;
    if (!elastic) {
      KL.setZero();
      for (int q = 0; q < cv.num_points(); ++q) KL += (k * cv.jxw(q)) * cv.grad(q) * cv.grad(q).transpose();
      A_.add_block(std::span<const int>(dofs.data(), 6), KL);
    } else {
      KE.setZero();
      for (int q = 0; q < cv.num_points(); ++q) {
        const auto& G = cv.grad(q);
        const double w = k * cv.jxw(q);
        // K(2a+i, 2b+j) = mu (δij ∇Na·∇Nb + ∂i Nb ∂j Na) + lambda ∂i Na ∂j Nb
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b) {
            const double gg = G.row(a).dot(G.row(b));
            for (int i = 0; i < 2; ++i)
              for (int j = 0; j < 2; ++j)
                KE(2 * a + i, 2 * b + j) +=
                    w * (mu * ((i == j ? gg : 0.0) + G(b, i) * G(a, j)) + lambda * G(a, i) * G(b, j));
          }
      }
      A_.add_block(std::span<const int>(dofs.data(), 12), KE);
    }
  }
  // Dirichlet rows: every boundary node (moving or fixed) in every component.
  for (const auto* list : {&moving_, &fixed_})
    for (int i : *list)
      for (int kk = 0; kk < bs; ++kk) A_.set_identity_row(bs * i + kk);
  assembly_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  lu_->factorize(A_);
}

Eigen::VectorXd MeshMotion::solve(const Eigen::VectorXd& g) {
  const int n = ref_.num_nodes();
  if (g.size() != 2 * n) {
    std::ostringstream os;
    os << "MeshMotion::solve: boundary displacement has " << g.size() << " entries, expected " << 2 * n;
    throw std::invalid_argument(os.str());
  }
  Eigen::VectorXd d(2 * n);
  if (opt_.model == MotionModel::kLaplace) {
    Eigen::VectorXd b(n);
    for (int c = 0; c < 2; ++c) {
      b.setZero();
      for (int i : moving_) b[i] = g[2 * i + c];
      const Eigen::VectorXd x = lu_->solve(b);
      for (int i = 0; i < n; ++i) d[2 * i + c] = x[i];
    }
  } else {
    Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * n);
    for (int i : moving_) b.segment<2>(2 * i) = g.segment<2>(2 * i);
    d = lu_->solve(b);
  }
  impose_boundary(d, g);
  return d;
}

void MeshMotion::impose_boundary(Eigen::VectorXd& d, const Eigen::VectorXd& g) const {
  for (int i : moving_) d.segment<2>(2 * i) = g.segment<2>(2 * i);
  for (int i : fixed_) d.segment<2>(2 * i).setZero();
}

int MeshMotion::moving_group_tag(const std::string& group) const {
  const int t = ref_.tag(group);
  if (std::find(moving_tags_.begin(), moving_tags_.end(), t) == moving_tags_.end())
    throw std::invalid_argument("MeshMotion: group '" + group + "' is not a moving group");
  return t;
}

Eigen::VectorXd MeshMotion::rigid_motion_data(const std::string& group, const Eigen::Vector2d& centre,
                                              double angle, const Eigen::Vector2d& translation) const {
  const int t = moving_group_tag(group);
  const double cs = std::cos(angle), sn = std::sin(angle);
  Eigen::Matrix2d R;
  R << cs, -sn, sn, cs;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * ref_.num_nodes());
  for (int i : ref_.nodes_on(t)) {
    const Eigen::Vector2d& X = ref_.nodes[i];
    const Eigen::Vector2d x = centre + R * (X - centre) + translation;
    g.segment<2>(2 * i) = x - X;
  }
  return g;
}

Eigen::VectorXd MeshMotion::rigid_rotation_rate_data(const std::string& group, const Eigen::Vector2d& centre,
                                                     double angle) const {
  const int t = moving_group_tag(group);
  const double cs = std::cos(angle), sn = std::sin(angle);
  Eigen::Matrix2d dR;
  dR << -sn, -cs, cs, -sn;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * ref_.num_nodes());
  for (int i : ref_.nodes_on(t)) g.segment<2>(2 * i) = dR * (ref_.nodes[i] - centre);
  return g;
}

Eigen::VectorXd MeshMotion::solve_rigid_rotation(const std::string& group, const Eigen::Vector2d& centre,
                                                 double angle) {
  return solve(rigid_motion_data(group, centre, angle));
}

std::vector<Eigen::Vector2d> MeshMotion::positions(const Eigen::VectorXd& d) const {
  const int n = ref_.num_nodes();
  if (d.size() != 2 * n) throw std::invalid_argument("MeshMotion::positions: wrong displacement size");
  std::vector<Eigen::Vector2d> x(n);
  for (int i = 0; i < n; ++i) x[i] = ref_.nodes[i] + d.segment<2>(2 * i);
  return x;
}

Mesh MeshMotion::moved(const Eigen::VectorXd& d) const {
  Mesh m = ref_;
  m.nodes = positions(d);
  return m;
}

MotionQuality MeshMotion::quality_after(const Eigen::VectorXd& d) const {
  const Mesh m = moved(d);
  MotionQuality r;
  try {
    check_cells(m, "MeshMotion");
  } catch (const std::runtime_error& e) {
    r.inverted = true;
    r.message = e.what();
  }
  const std::vector<double> q = cell_quality(m);
  r.min_quality = r.min_quality_moving = std::numeric_limits<double>::infinity();
  for (int c = 0; c < m.num_cells(); ++c) {
    r.min_quality = std::min(r.min_quality, q[c]);
    bool touches = false;
    for (int v : m.cells[c]) touches = touches || is_moving_[v];
    if (touches) r.min_quality_moving = std::min(r.min_quality_moving, q[c]);
  }
  return r;
}

double MeshMotion::min_quality_after(const Eigen::VectorXd& d) const {
  const MotionQuality r = quality_after(d);
  return r.inverted ? 0.0 : r.min_quality;
}

}  // namespace valvefsi::mesh
