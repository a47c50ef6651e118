#pragma once
// Runs a valve case — the valve_channel mesh with a [body] leaflet on a URDF hinge, or the
// block_channel with a block on a slide — on solver::RigidBodiesProblem, and writes its
// output folder (apps/run_case.hpp, with remeshes.csv and, for a leaflet, wss_profiles.csv).
//
// summary.json adds the angle statistics of the LAST full inflow period ("third cycle" for a
// three-period run): theta_max_deg, t_theta_max (shifted time: measured from the start of
// that period), theta_min_deg, and cycle_difference_deg = max |θ(t) − θ(t − T)| over that
// period (how periodic the solution has become); every period's θ_max; the leaflet's
// largest face-averaged wall shear stress; the indices with [indices]; stop_active_steps,
// impacts, min_mesh_quality.

#include "apps/case/case_config.hpp"
#include "apps/run_case.hpp"
#include "mesh/mesh_motion.hpp"
#include "physics/rigid_joint.hpp"

#include <Eigen/Core>

namespace valvefsi::solver {
struct RigidBodiesSetup;
}

namespace valvefsi::app {

void run_valve_case(const cases::CaseConfig& config, const RunOptions& options);

// The boundary of that name (CaseError if the case has none).
const cases::BoundaryConfig& case_boundary(const cases::CaseConfig& c, const std::string& name);
// What the valve runs support, checked before any work: a plug inflow along +x at the inlet,
// a natural outlet, no-slip walls. Throws CaseError naming the key.
void check_valve_case(const cases::CaseConfig& c);
// The case's [body] joint (body.joint, or the one named) from its URDF (CaseError on body.urdf
// if it cannot be read).
physics::RigidJoint read_case_joint(const cases::CaseConfig& c);
physics::RigidJoint read_case_joint(const cases::CaseConfig& c, const std::string& name);
// The case's mesh-motion settings (shared by the rigid and the flexible cases).
mesh::MeshMotionOptions motion_options(const cases::CaseConfig& c);
// What every rigid-bodies run takes from its case alike (one leaflet, a block, bodies on
// contact): the remeshing rules, impact location, the probes and the end time.
void set_remeshing_and_probes(const cases::CaseConfig& c, solver::RigidBodiesSetup& s);

// A body from a shape file as the physics sees it: the extent of its boundary group's nodes in
// its link frame (turned by theta about origin), along the link's −y (s) and across it (x) [m].
struct LinkFrameExtent {
  double s_lo = 0, s_hi = 0, x_lo = 0, x_hi = 0;
};
LinkFrameExtent link_frame_extent(const mesh::Mesh& m, const std::string& group, const Eigen::Vector2d& origin,
                                  double theta);

}  // namespace valvefsi::app
