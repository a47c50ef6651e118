#pragma once
// Boundary data of a flow case: the velocity each boundary prescribes at a point and time,
// and the pressure of a "pressure" boundary.

#include "apps/case/case_config.hpp"
#include "fem/dirichlet.hpp"
#include "physics/inflow_waveforms.hpp"
#include "physics/taylor_hood_space.hpp"
#include "physics/taylor_hood_space_3d.hpp"

#include <Eigen/Core>

namespace valvefsi::app {

// The boundary's pulse parameters (physics/inflow_waveforms.hpp has the waveforms).
physics::PulseWaveform pulse_of(const cases::BoundaryConfig& b);
// u(t) [m/s] of time_function = "aortic_pulse" (eq. VIII.12 of the thesis).
double aortic_pulse(const cases::BoundaryConfig& b, double t);

// Velocity [m/s] of a "velocity" boundary at x [m], time t [s]:
// peak_velocity · shape(x) · f(t) · direction.
Eigen::Vector2d inflow_velocity(const cases::BoundaryConfig& b, const Eigen::Vector2d& x, double t);

// f(t) of the boundary's time_function (1 for "constant").
double time_factor(const cases::BoundaryConfig& b, double t);
// The first time after t at which a boundary's time function has a kink (INFINITY: none; the
// ramp and the sine are smooth enough for BDF2), and the first over the case's boundaries.
double next_kink(const cases::BoundaryConfig& b, double t);
double next_kink(const cases::CaseConfig& c, double t);
// p(t) = pressure · f(t) [Pa] of a "pressure" boundary.
double boundary_pressure(const cases::BoundaryConfig& b, double t);

// A velocity inlet's [closed_phase]: whether t lies in it (the inlet is then a pressure
// boundary), and its pressure there, −back_pressure × the ramps [Pa] (0 outside it).
bool in_closed_phase(const cases::BoundaryConfig& b, double t);
double closed_phase_pressure(const cases::BoundaryConfig& b, double t);

// Collects the velocity conditions of all boundaries at time t. A node on two boundaries
// (a channel corner) takes the no-slip value: no-slip conditions are written last.
void flow_dirichlet(const cases::CaseConfig& config, const physics::TaylorHoodSpace& space, double t,
                    fem::DirichletConditions& bc);

// A 3D velocity inlet is a plane face normal to a coordinate axis: the flow enters along its
// inward normal, and a parabolic profile is 16 s (1 − s) r (1 − r) across its bounding
// rectangle (s, r in [0, 1] along the other two axes). Throws std::invalid_argument naming the
// boundary if its nodes do not lie in such a plane.
struct PlaneInlet {
  int axis = 0;                    // the normal's axis
  double inward = 1;               // +1 or −1: the normal's sign into the fluid
  Eigen::Vector3d lo, hi;          // the bounding box of the face's nodes
};
PlaneInlet plane_inlet(const mesh::TetMesh& mesh, const std::string& boundary);
Eigen::Vector3d inflow_velocity(const cases::BoundaryConfig& b, const PlaneInlet& inlet, const Eigen::Vector3d& x, double t);

// flow_dirichlet on tetrahedra.
void flow_dirichlet(const cases::CaseConfig& config, const physics::TaylorHoodSpace3& space, double t,
                    fem::DirichletConditions& bc);

}  // namespace valvefsi::app
