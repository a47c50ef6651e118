#pragma once
// Mesh motion by harmonic / pseudo-elastic extension of boundary displacements.
//
// The displacement d of every P2 node (mid nodes included, so the isoparametric map and
// curved boundaries follow) solves, on the REFERENCE configuration X,
//   Laplace:    -div(k grad d_c) = 0           for each component c, or
//   elasticity: -div(k sigma(d)) = 0, sigma = 2 mu eps + lambda tr(eps) I (plane strain,
//               mu = 1, lambda = 2 nu / (1 - 2 nu) from the Poisson ratio nu),
// with d = g on the nodes of the moving groups and d = 0 on every other boundary node
// (walls, inlet, outlet: fixed, no sliding). The per-cell stiffness is
//   k_K = (min_K' |K'| / |K|)^chi    (|K| the reference cell area, chi the stiffening),
// so the smallest cells (near the leaflet) are the stiffest and move almost rigidly.
//
// The operator is linear in g: d = E g. It is assembled and factorized with UMFPACK once
// in the constructor; every solve() is a pair of triangular solves (one per component for
// Laplace, one for elasticity). Boundary rows are identity rows, and the prescribed values
// are written back exactly after the solve, so moving nodes land exactly on g and fixed
// nodes stay exactly at zero.

#include "fem/csc_matrix.hpp"
#include "fem/umfpack_lu.hpp"
#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace valvefsi::mesh {

enum class MotionModel { kLaplace, kElasticity };

struct MeshMotionOptions {
  MotionModel model = MotionModel::kLaplace;
  double stiffening = 1.0;      // chi >= 0; 0 = constant stiffness
  double poisson_ratio = 0.3;   // elasticity only, in [0, 0.5)
  int quadrature_degree = 4;    // of the stiffness integrals on curved cells
};

struct MotionQuality {
  bool inverted = false;        // some cell has det J <= 0 (check_cells on the moved mesh)
  std::string message;          // check_cells' message if inverted
  double min_quality = 0;       // min radius ratio over all cells of the moved mesh
  double min_quality_moving = 0;  // min radius ratio over cells touching a moving node
};

class MeshMotion {
 public:
  // Throws std::out_of_range for an unknown group name, std::invalid_argument for bad
  // options, std::runtime_error for an inverted reference cell or a singular operator.
  MeshMotion(const Mesh& reference, const std::vector<std::string>& moving_groups,
             MeshMotionOptions options = {});
  ~MeshMotion();
  MeshMotion(const MeshMotion&) = delete;
  MeshMotion& operator=(const MeshMotion&) = delete;

  // d = E g. g has 2 entries per node (node-major: g[2i], g[2i+1]); only the entries at
  // moving nodes are read. Returns the displacement of every node (same layout).
  Eigen::VectorXd solve(const Eigen::VectorXd& boundary_displacement);
  // Writes the boundary values of g into a displacement d exactly (g at moving nodes, zero at
  // fixed ones): an LU solve, or a superposition of solves, reproduces them only to rounding.
  void impose_boundary(Eigen::VectorXd& d, const Eigen::VectorXd& g) const;

  // Boundary data of a rigid motion of one moving group: for its nodes X,
  //   g = c + R(angle)(X - c) + translation - X;   zero elsewhere.
  Eigen::VectorXd rigid_motion_data(const std::string& group, const Eigen::Vector2d& centre,
                                    double angle,
                                    const Eigen::Vector2d& translation = Eigen::Vector2d::Zero()) const;
  // d/d(angle) of rigid_motion_data: R'(angle)(X - c) on the group, zero elsewhere. E of
  // it is the mesh's shape derivative along the body's rotation (E is linear).
  Eigen::VectorXd rigid_rotation_rate_data(const std::string& group, const Eigen::Vector2d& centre,
                                           double angle) const;
  // solve(rigid_motion_data(group, centre, angle)).
  Eigen::VectorXd solve_rigid_rotation(const std::string& group, const Eigen::Vector2d& centre,
                                       double angle);

  // X + d, node by node.
  std::vector<Eigen::Vector2d> positions(const Eigen::VectorXd& d) const;
  // Copy of the reference mesh with nodes X + d (groups and facets kept).
  Mesh moved(const Eigen::VectorXd& d) const;
  // Radius-ratio minima and the inversion check of the moved mesh.
  MotionQuality quality_after(const Eigen::VectorXd& d) const;
  // Min radius ratio of the moved mesh, or 0 if any cell is inverted.
  double min_quality_after(const Eigen::VectorXd& d) const;

  const Mesh& reference() const { return ref_; }
  const MeshMotionOptions& options() const { return opt_; }
  const std::vector<int>& moving_nodes() const { return moving_; }  // sorted
  const std::vector<int>& fixed_nodes() const { return fixed_; }    // boundary, not moving
  const std::vector<double>& cell_stiffness() const { return stiffness_; }
  const fem::LuStatistics& statistics() const { return lu_->statistics(); }
  double assembly_seconds() const { return assembly_seconds_; }  // pattern + values

 private:
  void assemble();
  int moving_group_tag(const std::string& group) const;

  Mesh ref_;
  MeshMotionOptions opt_;
  std::vector<int> moving_tags_;
  std::vector<int> moving_, fixed_;
  std::vector<char> is_moving_;       // per node
  std::vector<double> stiffness_;     // per cell
  fem::CscMatrix A_;                  // n (Laplace) or 2n (elasticity) unknowns
  std::unique_ptr<fem::UmfpackLu> lu_;
  double assembly_seconds_ = 0;
};

}  // namespace valvefsi::mesh
