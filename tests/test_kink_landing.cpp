// Steps that land on the kinks of prescribed boundary data (issue 19: time.land_on_kinks).
//
// The model is Stokes' first problem, the reason a kink costs BDF2 its order on the valve
// cases: diffusion u_t = ν u_yy on [0, 1] whose wall value u(0, t) = g(t) is the TU/e aortic
// pulse (kinks at the joints of its arcs), and the time integral Q of the wall flux ν u_y(0, t)
// (the leaflet's angle integrates its moment in the same way). After a jump of g', the wall
// flux answers like √t, a response no step of Δt follows, and where the kink falls inside a
// step differs between the levels of a Δt family. With the steps landing on the kinks, BDF
// started again there and the steps ramped from 1e-5, the levels agree at second order.

#include "physics/inflow_waveforms.hpp"
#include "solver/time_stepper.hpp"
#include "tests/support/stop_after.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

using namespace valvefsi;

namespace {

physics::PulseWaveform pulse() {
  // REFERENCE.md's eq. VIII.12 on a period of 0.97 s, started at its backflow minimum (g' = 0,
  // so that the start is smooth): kinks at 0.30555 and 0.66445 s, inside a step of every level.
  physics::PulseWaveform w;
  w.period = 0.97, w.start_time = 0.685 * 0.97, w.mean = 0.04, w.amplitude = 0.11;
  return w;
}

// Interior nodes u_1 … u_{N-1} (u_0 = g(t), u_N = 0) and Q, by second differences.
class WallLayer final : public solver::TransientProblem {
 public:
  static constexpr int N = 200;
  static constexpr double nu = 1.0, h = 1.0 / N;

  WallLayer() {
    std::vector<std::vector<int>> groups;
    for (int i = 0; i + 1 < N - 1; ++i) groups.push_back({i, i + 1});
    J_ = fem::CscMatrix::from_couplings(N, groups, {{N - 1, 0}});
  }
  // The steady profile of the start's wall value, Q = 0.
  Eigen::VectorXd initial_state() override {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
    const double g0 = physics::aortic_pulse(pulse(), 0.0);
    for (int i = 0; i < N - 1; ++i) x[i] = g0 * (1 - (i + 1) * h);
    return x;
  }
  fem::CscMatrix& matrix() override { return J_; }
  solver::FlowSpace flow_space() const override { throw std::logic_error("a model without a flow"); }
  bool start_step(const solver::TimeState& ts, const solver::SolutionLevels& levels) override {
    ts_ = ts, levels_ = &levels;
    if (ts.dt_previous == 0) ++restarts_;
    return false;
  }
  void constrain(Eigen::VectorXd&) const override {}
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) override {
    const auto a = ts_.bdf().a;
    const double g = physics::aortic_pulse(pulse(), ts_.next_time()), k = nu / (h * h);
    F.resize(N);
    if (J) J->set_zero();
    for (int i = 0; i < N; ++i) {
      F[i] = (a[0] * x[i] + a[1] * levels_->now[i] + a[2] * levels_->before[i]) / ts_.dt;
      if (J) J->add(i, i, a[0] / ts_.dt);
    }
    for (int i = 0; i < N - 1; ++i) {  // u_{i+1} of the grid
      const double left = i == 0 ? g : x[i - 1], right = i == N - 2 ? 0.0 : x[i + 1];
      F[i] -= k * (left - 2 * x[i] + right);
      if (J) {
        J->add(i, i, 2 * k);
        if (i > 0) J->add(i, i - 1, -k);
        if (i < N - 2) J->add(i, i + 1, -k);
      }
    }
    F[N - 1] -= nu * (g - x[0]) / h;  // Q' = ν u_y(0)
    if (J) J->add(N - 1, 0, nu / h);
  }
  bool accept(Eigen::VectorXd&) override { return false; }
  std::vector<solver::Column> columns() const override { return {{"Q"}}; }
  std::vector<double> observe(const Eigen::VectorXd& x) override {
    Q_[std::lround(ts_.next_time() * 1e6)] = x[N - 1];  // by the microsecond: the grid times of every level
    return {x[N - 1]};
  }
  const std::map<long, double>& Q() const { return Q_; }
  int restarts() const { return restarts_; }

 private:
  fem::CscMatrix J_;
  solver::TimeState ts_;
  const solver::SolutionLevels* levels_ = nullptr;
  std::map<long, double> Q_;
  int restarts_ = 0;
};

struct Level {
  std::map<long, double> Q;
  int steps = 0, restarts = 0;
};

Level run(double dt, bool land, double grading = 0.05) {
  WallLayer model;
  solver::StepperSettings s;
  s.dt = dt, s.end = 1.0;
  s.newton = {1e-11, 1e-11, 5};  // a linear model: one iteration
  if (land) {
    s.next_kink = [](double t) { return physics::aortic_pulse_next_kink(pulse(), t); };
    s.event_grading = grading;  // the graded grid from Δt²/(4T) (0: doubling from event_step, 1e-5 s)
  }
  solver::TimeStepper stepper(model, s);
  stepper.run(false);
  return {model.Q(), stepper.statistics().steps, model.restarts()};
}

// max over the coarsest level's grid times of |Q_a − Q_b|
double difference(const Level& a, const Level& b, double coarse_dt) {
  double d = 0;
  for (int n = 1; n * coarse_dt <= 1.0 + 1e-12; ++n) {
    const long key = std::lround(n * coarse_dt * 1e6);
    d = std::max(d, std::abs(a.Q.at(key) - b.Q.at(key)));
  }
  return d;
}

}  // namespace

TEST(KinkLanding, TheAorticPulseKinksAreFoundOncePerJoint) {
  const auto w = pulse();
  double t = 0;
  std::vector<double> kinks;
  while ((t = physics::aortic_pulse_next_kink(w, t)) < 2.0) kinks.push_back(t);
  ASSERT_EQ(kinks.size(), 4u);
  const double expected[] = {0.30555, 0.66445, 1.27555, 1.63445};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(kinks[k], expected[k], 1e-12);
}

TEST(KinkLanding, BdfLevelsAgreeAtSecondOrderWhenTheStepsLandOnTheKinks) {
  const std::vector<double> dts = {0.01, 0.005, 0.0025, 0.00125, 0.000625};
  const int n = int(dts.size());
  std::vector<Level> graded, doubling, crossing;
  for (double dt : dts)
    graded.push_back(run(dt, true)), doubling.push_back(run(dt, true, 0.0)), crossing.push_back(run(dt, false));
  // Every landing level restarts BDF at the start and at each of the two kinks.
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(graded[k].restarts, 3);
    EXPECT_EQ(crossing[k].restarts, 1);
  }
  const auto orders = [&](const std::vector<Level>& v, const char* name) {
    std::vector<double> d, p;
    for (int k = 0; k + 1 < n; ++k) d.push_back(difference(v[k], v[k + 1], dts[0]));
    for (int k = 0; k + 1 < n - 1; ++k) p.push_back(std::log2(d[k] / d[k + 1]));
    std::printf("[ measured ] %-9s max |Q - Q/2| %.3e %.3e %.3e %.3e, orders %.2f %.2f %.2f, steps %d ... %d\n", name,
                d[0], d[1], d[2], d[3], p[0], p[1], p[2], v[0].steps, v[n - 1].steps);
    return p;
  };
  const auto p_graded = orders(graded, "graded"), p_doubling = orders(doubling, "doubling"), p_cross = orders(crossing, "crossing");
  // Measured: graded 2.01, 1.95, 2.00; doubling 1.90, 1.86, 1.74; crossing 2.25, 1.46, 1.68.
  // (Graded steps from a fixed first step of 1e-5 s, with a floor of Δt/25 under them: 1.93,
  // 1.96, 1.82, the finest pair's first steps not refined with Δt.)
  for (double p : p_graded) EXPECT_GT(p, 1.9);
  // Crossing the kinks the order is erratic (where a kink falls in a step differs between the
  // levels) and below 1.6 on one pair; doubling steps alone fall below the graded ones.
  EXPECT_LT(*std::min_element(p_cross.begin(), p_cross.end()), 1.6);
  EXPECT_LT(p_doubling.back(), p_graded.back() - 0.03);
}

// Stopped inside the graded steps after the first kink and restarted from the checkpoint, the
// run takes the uninterrupted run's steps and values to the bit.
TEST(KinkLanding, ARestartInsideTheGradedStepsRepeatsTheUninterruptedRun) {
  const auto dir = std::filesystem::temp_directory_path() / "valvefsi_kink_restart";
  std::filesystem::create_directories(dir);
  solver::StepperSettings s;
  s.dt = 0.005, s.end = 0.5, s.newton = {1e-11, 1e-11, 5};
  s.next_kink = [](double t) { return physics::aortic_pulse_next_kink(pulse(), t); };
  s.event_grading = 0.05;
  s.checkpoint_every = 1, s.checkpoint = dir / "checkpoint.bin";
  WallLayer straight;
  solver::TimeStepper(straight, s).run(false);
  WallLayer part;
  solver::TimeStepper first(part, s);
  testsupport::StopAfter stop(0.3056 + 0.004);  // 4 ms after the kink at 0.30555 s: inside the graded steps
  first.set_stop_criterion(stop);
  first.run(false);
  WallLayer rest;
  solver::TimeStepper(rest, s).run(true);
  std::map<long, double> joined = part.Q();
  joined.insert(rest.Q().begin(), rest.Q().end());
  std::printf("[ measured ] %zu values straight; %zu + %zu stopped and restarted\n", straight.Q().size(),
              part.Q().size(), rest.Q().size());
  ASSERT_EQ(joined.size(), straight.Q().size());
  for (const auto& [t, q] : straight.Q()) ASSERT_EQ(joined.at(t), q) << "t = " << t << " us";
  std::filesystem::remove_all(dir);
}
