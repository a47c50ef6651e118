#include "solver/rigid_bodies_problem.hpp"

#include "solver/mesh_section.hpp"
#include "solver/rigid_bodies_parts.hpp"
#include "solver/step_checks.hpp"

#include "physics/contact_walls.hpp"
#include "physics/valve_probes.hpp"

#include <cmath>
#include <stdexcept>

namespace valvefsi::solver {
namespace {

std::vector<physics::BodyTimeIntegrator> integrators(const RigidBodiesSetup& s) {
  const int K = int(s.setup.bodies.size());
  const bool partitioned = s.coupling.mode != physics::CouplingMode::Monolithic;
  if (partitioned && K != 1) throw std::invalid_argument("RigidBodiesProblem: partitioned coupling of one body only");
  if (s.body_family && K != 1) throw std::invalid_argument("RigidBodiesProblem: the (α, β, γ) integrator for one body only");
  return std::vector<physics::BodyTimeIntegrator>(
      K, s.body_family ? physics::BodyTimeIntegrator::newmark(*s.body_family, partitioned)
                       : physics::BodyTimeIntegrator::bdf());
}

}  // namespace

RigidBodiesProblem::RigidBodiesProblem(RigidBodiesSetup setup)
    : s_(std::move(setup)), bodies_(integrators(s_), s_.initial, s_.lower, s_.upper),
      seats_(int(s_.setup.bodies.size())), mesh_q_(s_.initial),
      reaction_(s_.setup.bodies.size(), 0.0), reaction_before_(s_.setup.bodies.size(), 0.0),
      rest_steps_(s_.setup.bodies.size(), 0) {
  if (s_.contact && int(s_.contact->shapes.size()) != bodies_.size())
    throw std::invalid_argument("RigidBodiesProblem: one contact shape per body");
  s_.remesh_lattice.origin = s_.initial;
  disc_ = std::make_shared<physics::HingedDiscretisation>(s_.setup, mesh_q_);
  build_mesh_parts();
  int tables = 0;
  if (one_body() && s_.leaflet_length > 0 && !s_.wss_profile_times.empty()) profile_table_ = tables++;
  if (partitioned()) coupling_table_ = tables++;
}

RigidBodiesProblem::~RigidBodiesProblem() = default;

void RigidBodiesProblem::build_mesh_parts() {
  parts_ = std::make_unique<MeshParts>();
  if (s_.inflow)
    parts_->inlet = physics::free_inlet_nodes(disc_->mesh(), s_.inlet_group, disc_->hinged().body_nodes(),
                                              s_.setup.no_slip_groups);
  parts_->inflow_rate = std::make_unique<physics::BoundaryFlowRate>(disc_->space(), std::vector<std::string>{s_.inlet_group});
  if (s_.leaflet_length > 0)
    parts_->shear = std::make_unique<physics::WallShearStress>(disc_->space(), s_.setup.hinge().body_group,
                                                               s_.setup.fluid.viscosity);
  if (s_.contact) parts_->contact = std::make_unique<LeafletsContact>(*s_.contact, s_, *disc_);
}

Eigen::VectorXd RigidBodiesProblem::initial_state() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(disc_->size());  // the fluid at rest, the bodies at rest
  for (int k = 0; k < bodies_.size(); ++k) x[dof(k)] = s_.initial[k];
  return x;
}

bool RigidBodiesProblem::needs_remesh(const TimeState& ts, const SolutionLevels&) {
  remeshed_ = false;
  const Eigen::VectorXd predicted = bodies_.predicted(ts.dt);
  quality_before_ = disc_->quality_at(predicted);
  if (quality_before_ < s_.remesh_quality) return true;  // the safety net, at any step
  const RemeshLattice& lattice = s_.remesh_lattice;
  const double ahead = lattice.horizon(ts.dt);
  return lattice.due_at(ts.time, ts.dt, ahead == ts.dt ? predicted : bodies_.predicted(ahead), mesh_q_,
                        s_.remesh_quality, [&](const Eigen::VectorXd& q) { return disc_->quality_at(q); });
}

RemeshReport RigidBodiesProblem::remesh(SolutionLevels& levels) {
  RemeshReport r;
  r.quality_before = quality_before_;
  r.nodes_before = disc_->mesh().num_nodes();
  const Eigen::VectorXd q_now = bodies_.coordinates(), q_before = bodies_.previous_coordinates();
  Eigen::VectorXd q_mesh = s_.remesh_lattice.mesh_at(q_now, mesh_q_);
  std::shared_ptr<physics::HingedDiscretisation> fresh;
  if (s_.remesh_lattice.on()) {
    const std::vector<double> point(q_mesh.data(), q_mesh.data() + q_mesh.size());
    const auto make = [&] {
      const mesh::Mesh& m = lattice_.mesh(point, [&] { return s_.setup.mesh_at(q_mesh); });
      return std::make_shared<physics::HingedDiscretisation>(s_.setup, q_mesh, m);
    };
    fresh = lattice_.get(point, make, disc_.get());
    // A quality remesh back onto the point in use: a new copy, not the one the levels are on.
    if (fresh == disc_) fresh = make();
  } else {
    fresh = std::make_shared<physics::HingedDiscretisation>(s_.setup, q_mesh);
  }
  if (s_.remesh_lattice.on() && !(fresh->quality_at(q_now) >= s_.remesh_quality)) {
    // The lattice's mesh, moved to the current pose, is poor or folded (the long TU/e leaflet's
    // tip passes the floor 0.015 rad after its start): this one mesh is made where the body is.
    q_mesh = q_now, ++off_lattice_remeshes_;
    fresh = std::make_shared<physics::HingedDiscretisation>(s_.setup, q_mesh);
  }
  Eigen::VectorXd now = fresh->transfer_from(*disc_, levels.now, q_now);
  Eigen::VectorXd before = fresh->transfer_from(*disc_, levels.before, q_before);
  if (levels.older.size() > 0)  // adaptive steps' third level, at its own configuration
    levels.older = fresh->transfer_from(*disc_, levels.older, disc_->hinged().coordinates(levels.older));
  disc_ = std::move(fresh), levels.now = std::move(now), levels.before = std::move(before);
  mesh_q_ = q_mesh;
  build_mesh_parts();
  positions_ready_ = false, remeshed_ = true, ++remeshes_;
  r.quality_after = disc_->quality_at(q_now);
  r.nodes_after = disc_->mesh().num_nodes();
  if (one_body()) r.coordinates = {q_mesh[0]};  // the angle the new mesh is made at
  return r;
}

double RigidBodiesProblem::relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const {
  double r = transferred ? 0.0 : TransientProblem::relative_error(e, x, false);
  for (int k = 0; k < bodies_.size(); ++k) {
    const double range = bodies_.upper(k) - bodies_.lower(k);
    r = std::max(r, std::abs(e[dof(k)]) / (std::isfinite(range) ? range : 1.0));
  }
  return r;
}

std::vector<std::string> RigidBodiesProblem::remesh_columns() const {
  return one_body() ? std::vector<std::string>{"theta [rad]"} : std::vector<std::string>{};
}

bool RigidBodiesProblem::start_step(const TimeState& ts, const SolutionLevels& levels) {
  ts_ = ts;
  if (!positions_ready_) {
    const Eigen::VectorXd q_now = bodies_.coordinates(), q_before = bodies_.previous_coordinates();
    x_now_ = disc_->positions_at(q_now, q_now), x_before_ = disc_->positions_at(q_before, q_now);
    positions_ready_ = true;
  }
  bodies_.start_step(ts.dt, ts.bdf());
  const physics::TimeLevels tl = time_levels(ts, levels);
  const auto dof_of = [this](int k) { return dof(k); };
  if (parts_->contact) {
    parts_->contact->set.select_candidates(levels.now, ts.dt);
    seats_.settle(parts_->contact->set, levels.now, dof_of);
  }
  bc_ = disc_->walls();
  // Switching the inlet's kind replaces its rows of the matrix.
  const bool phase = s_.inlet_pressure_phase && s_.inlet_pressure_phase(ts.next_time());
  const bool switched = phase != pressure_phase_;
  pressure_phase_ = phase;
  if (!phase && s_.inflow)
    for (int node : parts_->inlet) {
      const Eigen::Vector2d u = s_.inflow(disc_->mesh().nodes[node], ts.next_time());
      bc_.add(disc_->space().velocity(node, 0), u[0]), bc_.add(disc_->space().velocity(node, 1), u[1]);
    }
  free_bc_ = bc_;  // without the held angles: for their reactions
  held_dofs_ = seats_.hold(bc_, dof_of);
  // A trial of the event locator is the same step without the body's stops (an arrival's,
  // until located) or with the body held on its stop (a departure's, the located step too); any
  // other step (the stepper moved on, or cut the trial) ends the search.
  if (events_.searching() && (ts.time != events_.start_time() || std::abs(ts.dt - trial_dt_) > 1e-14 * trial_dt_))
    events_.reset();
  const bool held = events_.searching() && events_.event() == StopEventLocator::Event::Departure;
  if (held) bc_.add(dof(events_.body()), resting_stop(events_.body()));
  disc_->hinged().set_dirichlet(&bc_);
  disc_->set_time(ts.next_time());
  std::vector<const physics::BodyTimeIntegrator*> integrators;
  for (int k = 0; k < bodies_.size(); ++k) integrators.push_back(&bodies_.integrator(k));
  disc_->hinged().start_step(tl, integrators, &x_now_, &x_before_);
  c_ = fem::InequalityConstraints();
  stop_body_.clear();
  const bool unstopped = held || (events_.searching() && !events_.located());
  bodies_.add_stops(dof_of, c_, stop_body_, unstopped ? events_.body() : -1);
  if (parts_->contact) {
    parts_->contact->set.attach(c_);
    physics::LeafletSeats::strip(held_dofs_, c_);
  }
  held_reaction_.assign(bodies_.size(), 0.0);
  return switched;
}

void RigidBodiesProblem::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  disc_->hinged().assemble(x, F, J);
}

fem::NewtonReport RigidBodiesProblem::solve(fem::NewtonSolver& newton, Eigen::VectorXd& x) {
  if (partitioned()) return solve_partitioned(newton, x);
  return TransientProblem::solve(newton, x);
}

StepCheck RigidBodiesProblem::check(const Eigen::VectorXd& x, const fem::NewtonReport& report) {
  const StepCheck c = check_moving_mesh_step(
      report, parts_->contact ? &parts_->contact->set : nullptr, x,
      [&] {
        // A partitioned mode accepts the angle its last θ̈ gives: check that one.
        Eigen::VectorXd q = disc_->hinged().coordinates(x);
        if (partitioned()) q[0] = bodies_.integrator(0).position_from_acceleration(coupled_.qddot);
        return disc_->quality_at(q);
      },
      step_quality_);
  if (c.verdict == Verdict::Accept && s_.locate_impacts && !partitioned())
    if (auto shorten = locate_stop_event(x)) return *shorten;
  if (c.verdict == Verdict::Accept && !held_dofs_.empty()) {
    // A held leaflet's reaction, the residual of its moment balance: the wall can only push.
    const Eigen::VectorXd F = unheld_residual(x);
    if (seats_.release_pulled(F, [this](int k) { return dof(k); }, held_reaction_)) return {Verdict::Redo, ""};
  }
  return c;
}

std::optional<StepCheck> RigidBodiesProblem::locate_stop_event(const Eigen::VectorXd& x) {
  using Event = StopEventLocator::Event;
  if (events_.searching()) {
    const int k = events_.body();
    const bool arrival = events_.event() == Event::Arrival;
    held_reaction_now_ = arrival ? 0.0 : held_stop_reaction(x, k);
    if (events_.located()) {  // the located step: the body arrives, or is let go, at its end
      (arrival ? located_body_ : departing_body_) = k;
      events_.reset();
      return std::nullopt;
    }
    trial_dt_ = arrival ? events_.next(ts_.dt, x[dof(k)]) : events_.next_departure(ts_.dt, held_reaction_now_);
    return StepCheck{Verdict::Shorten, arrival ? "locating an impact" : "locating a departure", trial_dt_};
  }
  for (std::size_t i = 0; i < stop_body_.size(); ++i) {
    const int k = stop_body_[i];
    if (!(c_.lambda[int(i)] > 0) || bodies_.was_on_stop(k)) continue;
    const bool lower = c_.rows[i].front().second > 0;  // q − lower ≥ 0, or upper − q ≥ 0
    const physics::BodyState& n = bodies_.now(k);
    trial_dt_ = events_.start(ts_.time, ts_.dt, k, lower ? bodies_.lower(k) : bodies_.upper(k), lower ? -1.0 : 1.0,
                              n.q, n.qdot, n.qddot);
    if (trial_dt_ > 0) return StepCheck{Verdict::Shorten, "locating an impact", trial_dt_};
    return std::nullopt;
  }
  return start_departure();
}

std::optional<StepCheck> RigidBodiesProblem::start_departure() {
  // A body that rested on a stop pushing it (reaction > 0) and is off it at this step's end
  // left somewhere inside the step.
  std::vector<char> stopped(bodies_.size(), 0);
  for (std::size_t i = 0; i < stop_body_.size(); ++i)
    if (c_.lambda[int(i)] > 0) stopped[stop_body_[i]] = 1;
  for (int k = 0; k < bodies_.size(); ++k) {
    // A body that leaves in the impulse step after its arrival (solver/step_control.hpp) leaves
    // with it. Right after that step, the reaction it ended with is the impulse, not the push
    // the held trials continue: the push at the step's start is then not known (the locator
    // takes its scale from the first trial).
    if (rest_steps_[k] < 2 || !bodies_.was_on_stop(k) || stopped[k] || seats_.held(k)) continue;
    const bool after_impulse = rest_steps_[k] == 2;
    if (!after_impulse && !(reaction_[k] > 0)) continue;
    trial_dt_ = after_impulse ? events_.start_departure(ts_.time, ts_.dt, k, NAN, 0, 0)
                              : events_.start_departure(ts_.time, ts_.dt, k, reaction_[k], reaction_before_[k], reaction_dt_);
    return StepCheck{Verdict::Shorten, "locating a departure", trial_dt_};
  }
  return std::nullopt;
}

Eigen::VectorXd RigidBodiesProblem::unheld_residual(const Eigen::VectorXd& x) {
  Eigen::VectorXd F(x.size());
  disc_->hinged().set_dirichlet(&free_bc_);
  disc_->hinged().assemble(x, F, nullptr);
  disc_->hinged().set_dirichlet(&bc_);
  return F;
}

double RigidBodiesProblem::held_stop_reaction(const Eigen::VectorXd& x, int k) {
  // The residual of the held angle's moment balance, without the hold, is the stop's push.
  return unheld_residual(x)[dof(k)] * stop_row_sign(k);
}

double RigidBodiesProblem::resting_stop(int k) const {
  const double q = bodies_.now(k).q, lo = bodies_.lower(k), hi = bodies_.upper(k);
  return std::abs(q - lo) <= std::abs(q - hi) ? lo : hi;
}

void RigidBodiesProblem::record_stop_reactions(const std::vector<char>& on_stop) {
  // The multiplier of a stop row q − lower ≥ 0 (or upper − q ≥ 0) is the wall's push.
  std::vector<double> r(bodies_.size(), 0.0);
  for (std::size_t i = 0; i < stop_body_.size(); ++i) r[stop_body_[i]] += std::max(0.0, c_.lambda[int(i)]);
  if (departing_body_ >= 0) r[departing_body_] = 0;  // let go where the push vanished
  reaction_before_ = std::move(reaction_), reaction_ = std::move(r), reaction_dt_ = ts_.dt;
  for (int k = 0; k < bodies_.size(); ++k) rest_steps_[k] = on_stop[k] ? rest_steps_[k] + 1 : 0;
}

bool RigidBodiesProblem::accept(Eigen::VectorXd& x) {
  const int K = bodies_.size();
  std::vector<char> on_stop(K, 0);
  std::vector<physics::BodyState> next(K);
  stops_ = 0;
  if (partitioned()) {
    next[0] = bodies_.integrator(0).state_from_acceleration(coupled_.qddot);
    stop_moment_ = coupled_.stop_force, on_stop[0] = coupled_.on_lower || coupled_.on_upper;
    stops_ = on_stop[0];
    x[dof(0)] = next[0].q;  // the explicit mode accepts F/I after its solve: the angle follows it
  } else {
    for (std::size_t i = 0; i < stop_body_.size(); ++i)
      if (c_.lambda[int(i)] > 0) on_stop[stop_body_[i]] = 1, ++stops_;
    for (int k = 0; k < K; ++k) next[k] = bodies_.integrator(k).state(x[dof(k)]);
    stop_moment_ = one_body() && c_.lambda.size() == 2 ? c_.lambda[0] - c_.lambda[1] : 0.0;
  }
  if (located_body_ >= 0 && !on_stop[located_body_]) on_stop[located_body_] = 1, ++stops_;
  if (departing_body_ >= 0) {  // held on its stop to the step's end, where it leaves
    on_stop[departing_body_] = 1, ++stops_;
    if (one_body()) stop_moment_ = stop_row_sign(0) * held_reaction_now_;
  }
  if (!partitioned()) record_stop_reactions(on_stop);
  located_body_ = departing_body_ = -1;
  on_stop_ = stops_ > 0;
  const bool impact = bodies_.accept(next, on_stop);
  disc_->hinged().move_mesh(bodies_.coordinates());
  if (one_body()) moment_ = disc_->hinged().fluid_moment(x);
  stop_active_steps_ += on_stop_;
  closed_ = one_body() && on_stop[0] && bodies_.now(0).q <= s_.lower[0] + 1e-9 * std::max(1.0, std::abs(s_.lower[0]));
  accept_contacts(x);
  min_quality_ = std::min(min_quality_, step_quality_);
  positions_ready_ = false;
  return impact;
}

void RigidBodiesProblem::accept_contacts(const Eigen::VectorXd& x) {
  contacts_ = 0, force_ = 0, gap_ = INFINITY, seated_ = 0;
  if (!parts_->contact) return;
  auto& set = parts_->contact->set;
  const int first_contact = c_.size() - set.candidates();
  const auto states = set.accept_step(x, c_, ts_.dt);
  for (const auto& s : states) contacts_ += s.force > 0, force_ += s.force, gap_ = std::min(gap_, s.gap);
  // A leaflet pressed on a wall is held there from the next step on.
  seats_.seat(states, c_, first_contact, [this](int k) { return dof(k); }, bodies_);
  std::vector<char> on_wall(bodies_.size(), 0);
  for (const auto& s : states)
    if (s.force > 0 && s.wall >= 0) on_wall[s.surface] = 1;
  for (int k = 0; k < bodies_.size(); ++k) {
    if (held_reaction_[k] > 0) ++contacts_, force_ += held_reaction_[k];
    seated_ += on_wall[k] || seats_.held(k);
  }
  min_gap_ = std::min(min_gap_, gap_);
  contact_active_steps_ += contacts_ > 0;
}

void RigidBodiesProblem::save(CheckpointWriter& w) const {
  auto& s = w.section("rigid_bodies", 3);
  s.put(mesh_q_).put(bodies_.state()).put(seats_.state()).put(pressure_phase_);
  s.put(reaction_).put(reaction_before_).put(reaction_dt_).put(std::vector<double>(rest_steps_.begin(), rest_steps_.end()));
  s.put(off_lattice_remeshes_);
  s.put(stop_active_steps_).put(contact_active_steps_).put(remeshes_).put(min_quality_).put(min_gap_);
  s.put(std::int64_t(next_profile_));
  s.put(parts_->contact ? parts_->contact->set.memory() : std::vector<double>{});
  save_mesh_section(w, disc_->motion().reference());
}

void RigidBodiesProblem::load(const CheckpointReader& r) {
  auto s = r.section("rigid_bodies", 3);
  mesh_q_ = s.vector();
  const std::vector<double> bodies = s.reals(), seats = s.reals();
  pressure_phase_ = s.flag();
  reaction_ = s.reals(), reaction_before_ = s.reals(), reaction_dt_ = s.real();
  const std::vector<double> rest = s.reals();
  for (double v : rest)
    if (!(v >= 0 && v <= 1e9)) s.corrupt("a body's steps at rest out of range");
  rest_steps_.assign(rest.begin(), rest.end());
  off_lattice_remeshes_ = int(s.integer());
  stop_active_steps_ = int(s.integer()), contact_active_steps_ = int(s.integer()), remeshes_ = int(s.integer());
  min_quality_ = s.real(), min_gap_ = s.real();
  next_profile_ = std::size_t(s.integer());
  const std::vector<double> contact_memory = s.reals();
  s.finish();
  try {
    bodies_.set_state(bodies), seats_.set_state(seats);
  } catch (const std::invalid_argument& e) {
    s.corrupt(e.what());
  }
  if (mesh_q_.size() != bodies_.size() || int(reaction_.size()) != bodies_.size() ||
      int(reaction_before_.size()) != bodies_.size() || int(rest_steps_.size()) != bodies_.size())
    s.corrupt("another number of bodies");
  disc_ = std::make_shared<physics::HingedDiscretisation>(s_.setup, mesh_q_, load_mesh_section(r));
  build_mesh_parts();
  try {
    if (parts_->contact) parts_->contact->set.set_memory(contact_memory);
  } catch (const std::invalid_argument& e) {
    s.corrupt(e.what());
  }
  disc_->hinged().place_mesh(bodies_.coordinates());
  positions_ready_ = false;
}

}  // namespace valvefsi::solver
