#pragma once
// Remeshing on a lattice of body coordinates, so that every run of a time-step family makes
// the same meshes. Left to the quality trigger alone, each Δt remeshes at its own angle, and
// Gmsh's mesh jumps with round-off changes of the angle: the levels then differ by a transfer
// error that does not shrink with Δt. With a step s > 0, a new mesh is made only at the
// initial coordinates plus multiples of s, and a remesh is due when the predicted coordinates
// are a step away from the mesh's; the mesh motion carries the lattice mesh to the current
// pose. The quality trigger stays as a safety net (choose s small enough that it never fires).

#include <Eigen/Core>

#include <cmath>

namespace valvefsi::solver {

struct RemeshLattice {
  double step = 0;          // [rad]; 0: remesh on quality alone, at the current coordinates
  Eigen::VectorXd origin;   // the lattice's point 0 (the bodies at t = 0); empty: the old mesh's
  // [s] > 0: a lattice remesh is only considered at multiples of this time, so that every
  // level of a time-step family (whose steps divide it) remeshes at the same times, onto the
  // same meshes. With the angle lattice alone each level remeshes at the first of its own
  // steps past the due angle, up to a step apart, and the transfer's error enters the levels
  // at times that differ by O(Δt) (on the TU/e case sharing the times raised the observed
  // order only from 1.52 to 1.67: validation/README.md, issue 19). Whether it is due is then
  // decided on the coordinates predicted one such time ahead, where the mesh must also stay
  // above the quality trigger (which remains a safety net at every step).
  double time_step = 0;

  bool on() const { return step > 0; }
  // A lattice remesh may be made at time t (a step of dt starts there).
  bool considered_at(double t, double dt) const {
    return !(time_step > 0) || std::abs(t - time_step * std::round(t / time_step)) <= 1e-9 * dt;
  }
  // How far ahead the coordinates are predicted for `due_at`: the next step, or the next
  // remesh time.
  double horizon(double dt) const { return time_step > 0 ? time_step : dt; }
  // The lattice's decision for a step of dt from t, `ahead` being the coordinates predicted
  // horizon(dt) ahead: due if considered at t and, before the next remesh time, the mesh would
  // be a lattice step away or (with a remesh time step) below the quality `trigger`.
  template <class Quality>
  bool due_at(double t, double dt, const Eigen::VectorXd& ahead, const Eigen::VectorXd& mesh, double trigger,
              Quality quality_at) const {
    if (!considered_at(t, dt)) return false;
    return due(ahead, mesh) || (time_step > 0 && quality_at(ahead) < trigger);
  }
  // The predicted coordinates have moved a step (or more) from the mesh's.
  bool due(const Eigen::VectorXd& predicted, const Eigen::VectorXd& mesh) const {
    return on() && (predicted - mesh).cwiseAbs().maxCoeff() >= step;
  }
  // Where the new mesh is made: the current coordinates, or the nearest lattice point (at
  // least one step from the old mesh's along the coordinate that moved most, so that a
  // remesh the quality forces changes the mesh). Lattice points are origin + k step, each
  // computed from the origin, so every Δt level makes a mesh at bitwise the same angle
  // whatever path of remeshes led there (Gmsh's mesh can change with the angle's last bit),
  // and a mesh made off the lattice (the problems' fallback when the lattice's mesh is poor
  // at the current pose) returns to it at the next remesh.
  Eigen::VectorXd mesh_at(const Eigen::VectorXd& now, const Eigen::VectorXd& mesh) const {
    if (!on()) return now;
    const Eigen::VectorXd& base = origin.size() == now.size() ? origin : mesh;
    Eigen::VectorXd k = ((now - base) / step).array().round();
    if (((base + step * k) - mesh).cwiseAbs().maxCoeff() < 1e-9 * step) {
      Eigen::Index i = 0;
      const Eigen::VectorXd moved = now - mesh;
      moved.cwiseAbs().maxCoeff(&i);
      k[i] += moved[i] >= 0 ? 1 : -1;
    }
    return base + step * k;
  }
};

}  // namespace valvefsi::solver
