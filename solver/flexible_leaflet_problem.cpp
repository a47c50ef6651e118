#include "solver/flexible_leaflet_problem.hpp"

#include "solver/flexible_leaflet_parts.hpp"
#include "solver/mesh_section.hpp"
#include "solver/step_checks.hpp"

#include "physics/contact_walls.hpp"
#include "physics/valve_probes.hpp"

#include <cmath>
#include <stdexcept>

namespace valvefsi::solver {

FlexibleLeafletProblem::FlexibleLeafletProblem(FlexibleLeafletSetup setup)
    : s_(std::move(setup)), reference_(s_.initial_angles) {
  s_.remesh_lattice.origin = s_.initial_angles;
  disc_ = std::make_unique<physics::FlexibleDiscretisation>(s_.setup, reference_);
  build_mesh_parts();
}

FlexibleLeafletProblem::~FlexibleLeafletProblem() = default;

void FlexibleLeafletProblem::build_mesh_parts() {
  parts_ = std::make_unique<MeshParts>();
  if (s_.inflow)
    parts_->inlet = physics::free_inlet_nodes(disc_->mesh(), s_.inlet_group, disc_->flow().body_nodes(),
                                              s_.setup.no_slip_groups);
  parts_->inflow_rate = std::make_unique<physics::BoundaryFlowRate>(disc_->space(), std::vector<std::string>{s_.inlet_group});
  parts_->shear = std::make_unique<physics::WallShearStress>(disc_->space(), s_.setup.coupling.body_group,
                                                             s_.setup.fluid.viscosity);
  if (s_.contact) parts_->contact = std::make_unique<LeafletContact>(*disc_, *s_.contact, s_.contact_group);
}

Eigen::VectorXd FlexibleLeafletProblem::initial_state() {
  disc_->beam().set_state(s_.initial_angles);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(disc_->size());
  x.segment(disc_->beam().offset(), disc_->beam().segments()) = s_.initial_angles;
  shape_row(0, 0, s_.initial_angles);
  return x;
}

bool FlexibleLeafletProblem::needs_remesh(const TimeState& ts, const SolutionLevels& levels) {
  remeshed_ = false;
  const auto predicted_in = [&](double h) -> Eigen::VectorXd {
    return angles(levels.now) + h * disc_->beam().history().rate_n;
  };
  const Eigen::VectorXd predicted = predicted_in(ts.dt);
  quality_before_ = disc_->quality_at(predicted);
  if (quality_before_ < s_.remesh_quality) return true;  // the safety net, at any step
  const RemeshLattice& lattice = s_.remesh_lattice;
  return lattice.due_at(ts.time, ts.dt, predicted_in(lattice.horizon(ts.dt)), reference_, s_.remesh_quality,
                        [&](const Eigen::VectorXd& q) { return disc_->quality_at(q); });
}

double FlexibleLeafletProblem::relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const {
  const double beam = angles(e).lpNorm<Eigen::Infinity>();
  return transferred ? beam : std::max(TransientProblem::relative_error(e, x, false), beam);
}

RemeshReport FlexibleLeafletProblem::remesh(SolutionLevels& levels) {
  RemeshReport r;
  r.quality_before = quality_before_;
  r.nodes_before = disc_->mesh().num_nodes();
  const Eigen::VectorXd th_n = angles(levels.now);
  Eigen::VectorXd th_mesh = s_.remesh_lattice.mesh_at(th_n, reference_);
  auto fresh = std::make_unique<physics::FlexibleDiscretisation>(s_.setup, th_mesh);
  if (s_.remesh_lattice.on() && !(fresh->quality_at(th_n) >= s_.remesh_quality)) {
    // The lattice's mesh, bent to the current shape, is poor or folded: this one is made at it.
    th_mesh = th_n;
    fresh = std::make_unique<physics::FlexibleDiscretisation>(s_.setup, th_mesh);
  }
  reference_ = th_mesh;
  fresh->beam().set_history(disc_->beam().history());
  Eigen::VectorXd now = fresh->transfer_from(*disc_, levels.now), before = fresh->transfer_from(*disc_, levels.before);
  if (levels.older.size() > 0) levels.older = fresh->transfer_from(*disc_, levels.older);  // adaptive steps' third level
  disc_ = std::move(fresh), levels.now = std::move(now), levels.before = std::move(before);
  build_mesh_parts();
  positions_ready_ = false, remeshed_ = true, ++remeshes_;
  r.quality_after = disc_->quality_at(th_n);
  r.nodes_after = disc_->mesh().num_nodes();
  return r;
}

bool FlexibleLeafletProblem::start_step(const TimeState& ts, const SolutionLevels& levels) {
  ts_ = ts;
  if (!positions_ready_) {
    const Eigen::VectorXd th_n = angles(levels.now);
    x_now_ = disc_->positions_at(th_n, th_n), x_before_ = disc_->positions_at(angles(levels.before), th_n);
    positions_ready_ = true;
  }
  disc_->beam().start_step(ts.dt, ts.bdf());
  const physics::TimeLevels tl = time_levels(ts, levels);
  bc_ = disc_->walls();
  const double U = s_.inflow ? s_.inflow(ts.next_time()) : 0.0;
  for (int node : parts_->inlet) bc_.add(disc_->space().velocity(node, 0), U), bc_.add(disc_->space().velocity(node, 1), 0.0);
  disc_->set_time(ts.next_time());
  disc_->flow().set_dirichlet(&bc_);
  disc_->flow().start_step(tl, &x_now_, &x_before_);
  c_ = fem::InequalityConstraints();
  if (parts_->contact) {
    parts_->contact->set.select_candidates(levels.now, ts.dt);
    parts_->contact->set.attach(c_);
  }
  return false;
}

void FlexibleLeafletProblem::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  disc_->flow().assemble(x, F, J);
}

fem::InequalityConstraints* FlexibleLeafletProblem::constraints() { return parts_->contact ? &c_ : nullptr; }

StepCheck FlexibleLeafletProblem::check(const Eigen::VectorXd& x, const fem::NewtonReport& report) {
  return check_moving_mesh_step(report, parts_->contact ? &parts_->contact->set : nullptr, x,
                                [&] { return disc_->quality_at(angles(x)); }, step_quality_);
}

bool FlexibleLeafletProblem::accept(Eigen::VectorXd& x) {
  disc_->beam().accept_step(x);
  disc_->flow().move_mesh(angles(x));
  contacts_ = 0, contact_force_ = 0, contact_gap_ = NAN;
  if (parts_->contact) {
    contact_gap_ = INFINITY;
    for (const auto& c : parts_->contact->set.accept_step(x, c_, ts_.dt)) {
      contacts_ += c.force > 0, contact_force_ += c.force;
      contact_gap_ = std::min(contact_gap_, c.gap);
    }
    contact_active_steps_ += contacts_ > 0;
    contact_force_max_ = std::max(contact_force_max_, contact_force_);
  }
  min_quality_ = std::min(min_quality_, step_quality_);
  positions_ready_ = false;
  return false;
}

void FlexibleLeafletProblem::save(CheckpointWriter& w) const {
  const physics::BeamHistory h = disc_->beam().history();
  auto& s = w.section("flexible_leaflet", 2);
  s.put(reference_).put(h.theta_n).put(h.theta_nn).put(h.rate_n).put(h.rate_nn);
  for (const auto* points : {&h.centre_n, &h.centre_nn, &h.velocity_n, &h.velocity_nn}) {
    s.put(std::int64_t(points->size()));
    for (const auto& p : *points) s.put(p[0]).put(p[1]);
  }
  s.put(contact_active_steps_).put(remeshes_).put(contact_force_max_).put(min_quality_).put(std::int64_t(next_profile_));
  s.put(parts_->contact ? parts_->contact->set.memory() : std::vector<double>{});
  save_mesh_section(w, disc_->motion().reference());
}

void FlexibleLeafletProblem::load(const CheckpointReader& r) {
  auto s = r.section("flexible_leaflet", 2);
  const int N = disc_->beam().segments();
  physics::BeamHistory h;
  reference_ = s.vector(), h.theta_n = s.vector(), h.theta_nn = s.vector(), h.rate_n = s.vector(), h.rate_nn = s.vector();
  for (auto* points : {&h.centre_n, &h.centre_nn, &h.velocity_n, &h.velocity_nn}) {
    // The count is checked before the resize: a damaged one must not allocate.
    if (s.integer() != N) s.corrupt("a beam of another number of segments");
    points->resize(std::size_t(N));
    for (auto& p : *points) p[0] = s.real(), p[1] = s.real();
  }
  contact_active_steps_ = int(s.integer()), remeshes_ = int(s.integer());
  contact_force_max_ = s.real(), min_quality_ = s.real(), next_profile_ = std::size_t(s.integer());
  const std::vector<double> contact_memory = s.reals();
  s.finish();
  for (const auto* v : {&reference_, &h.theta_n, &h.theta_nn, &h.rate_n, &h.rate_nn})
    if (v->size() != N) s.corrupt("a beam of another number of segments");
  disc_ = std::make_unique<physics::FlexibleDiscretisation>(s_.setup, reference_, load_mesh_section(r));
  disc_->beam().set_history(h);
  build_mesh_parts();
  try {
    if (parts_->contact) parts_->contact->set.set_memory(contact_memory);
  } catch (const std::invalid_argument& e) {
    s.corrupt(e.what());
  }
  disc_->flow().place_mesh(h.theta_n);
  positions_ready_ = false;
}

}  // namespace valvefsi::solver
