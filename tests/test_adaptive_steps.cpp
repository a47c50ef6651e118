// Adaptive BDF2 steps (issue 20): the local error estimate of solver/bdf_error_estimate.hpp
// against the true local error of steps of unequal sizes, the controller of
// solver/step_control.hpp, and the one time stepper driving an ODE with a fast transient and a
// known solution: the global error falls as tol^(2/3) (a local error ~ tol per step, and
// ~ tol^(-1/3) steps), the steps follow the solution's time scale, and a restart from a
// checkpoint repeats the uninterrupted run.

#include "solver/bdf_error_estimate.hpp"
#include "solver/step_control.hpp"
#include "solver/time_stepper.hpp"
#include "tests/support/stop_after.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

using namespace valvefsi;
using solver::bdf_error_estimate;

namespace {

// y' = −k (y − g(t)) + g'(t), g = sin 2πt: y = g + (y(0) − g(0)) e^{−kt}.
struct Transient {
  double k = 40, y0 = 1;
  double g(double t) const { return std::sin(2 * M_PI * t); }
  double dg(double t) const { return 2 * M_PI * std::cos(2 * M_PI * t); }
  double exact(double t) const { return g(t) + (y0 - g(0)) * std::exp(-k * t); }
  double f(double t, double y) const { return -k * (y - g(t)) + dg(t); }
};

// One BDF step of size h to t from exact values at t − h, t − h − h1 (linear: solved exactly).
double bdf_step(const Transient& ode, int order, double t, double h, double h1) {
  const auto c = fem::bdf_coefficients(order == 2 ? fem::BdfOrder::Two : fem::BdfOrder::One, h, h1).a;
  const double rhs = -(c[1] * ode.exact(t - h) + (order == 2 ? c[2] * ode.exact(t - h - h1) : 0.0)) / h +
                     ode.k * ode.g(t) + ode.dg(t);
  return rhs / (c[0] / h + ode.k);
}

}  // namespace

// For steps of ratio 0.5 … 2 (and the step before of ratio 0.5 … 2), the estimate is the true
// local error to within 5 % (h ≤ 1e-3, where the neglected terms are O(k h) of it).
TEST(BdfErrorEstimate, TracksTheTrueLocalErrorOfUnequalSteps) {
  Transient ode;
  ode.y0 = 0;  // the smooth solution alone: x''' of order (2π)³
  const double t = 0.3;
  double worst = 0;
  for (int order : {1, 2})
    for (double w : {0.5, 1.0, 2.0})
      for (double w1 : {0.5, 1.0, 2.0}) {
        const double h = 5e-4, h1 = h / w, h2 = h1 / w1;
        const auto e = bdf_error_estimate(order, h, h1, h2);
        ASSERT_EQ(e.order, order);
        const double y = bdf_step(ode, order, t, h, h1);
        const double P = e.predictor[0] * ode.exact(t - h) + e.predictor[1] * ode.exact(t - h - h1) +
                         e.predictor[2] * ode.exact(t - h - h1 - h2);
        const double estimate = e.factor * (y - P), truth = y - ode.exact(t);
        worst = std::max(worst, std::abs(estimate / truth - 1));
        EXPECT_NEAR(estimate / truth, 1.0, 0.05) << "order " << order << ", ratios " << w << ", " << w1;
      }
  std::printf("[ measured ] estimate / true local error - 1: worst %.2e over 18 step patterns\n", worst);
  EXPECT_NEAR(bdf_error_estimate(2, 1, 1, 1).factor, 2.0 / 11, 1e-15);  // Milne's constant
  EXPECT_NEAR(bdf_error_estimate(1, 1, 1, 0).factor, 1.0 / 3, 1e-15);
  EXPECT_EQ(bdf_error_estimate(2, 1, 1, 0).order, 0);  // no x^{n-2}: no estimate
}

TEST(StepControl, AdaptiveStepsFollowTheErrorAndHoldNearlyConstantSizes) {
  solver::StepControl c(1e-3, 4, {true, 1e-4, 1e-5, 1e-2});
  c.accepted(1e-3, false, -1, 2);  // no estimate: doubles
  EXPECT_DOUBLE_EQ(c.proposal(), 2e-3);
  c.accepted(2e-3, false, 0.8, 2);  // 0.9 · 0.8^{-1/3} = 0.97: accepted, the size stays
  EXPECT_DOUBLE_EQ(c.proposal(), 2e-3);
  c.accepted(1e-3, false, 0.2, 2);  // 1.54: grows
  EXPECT_NEAR(c.proposal(), 1e-3 * 0.9 * std::pow(0.2, -1.0 / 3), 1e-15);
  c.accepted(1e-3, false, 0.25, 2);  // 1.43: below 1.5, the size stays
  EXPECT_DOUBLE_EQ(c.proposal(), 1e-3);
  c.accepted(1e-3, false, 1e-6, 2);  // at most twice, at most dt_max
  EXPECT_DOUBLE_EQ(c.proposal(), 2e-3);
  c.accepted(8e-3, false, 1e-6, 2);
  EXPECT_DOUBLE_EQ(c.proposal(), 1e-2);
  double dt = 1e-3;
  ASSERT_TRUE(c.retry(8, 2, dt));  // 0.9 / 2: the retry
  EXPECT_NEAR(dt, 0.45e-3, 1e-15);
  dt = 1e-5;
  EXPECT_FALSE(c.retry(8, 2, dt));  // at dt_min: taken
  // A Newton failure caps the steps at the size that converged for `kWait` steps.
  c.accepted(5e-4, true, 1e-6, 2);
  for (int k = 0; k < solver::StepControl::kWait; ++k) {
    EXPECT_DOUBLE_EQ(c.proposal(), 5e-4);
    c.accepted(5e-4, false, 1e-6, 2);
  }
  EXPECT_DOUBLE_EQ(c.proposal(), 1e-3);
  // An impact's impulse step is the next proposal.
  c.ramp_from(1e-5);
  EXPECT_DOUBLE_EQ(c.take(0, 1), 1e-5);
  // On levels carried over from another mesh, an estimate may shrink the step, not grow it;
  // without an estimate (after the impulse) the step still doubles.
  c.accepted(1e-5, false, solver::StepControl::kNoEstimate, 2, /*grow=*/false);
  EXPECT_DOUBLE_EQ(c.proposal(), 2e-5);
  c.accepted(2e-5, false, 1e-3, 2, /*grow=*/false);
  EXPECT_DOUBLE_EQ(c.proposal(), 2e-5);
  double shrunk = 2e-5;
  ASSERT_TRUE(c.retry(2, 2, shrunk));  // above the tolerance: taken again smaller
  EXPECT_NEAR(shrunk, 2e-5 * 0.9 * std::pow(2.0, -1.0 / 3), 1e-18);
  c.accepted(1e-3, false, solver::StepControl::kHoldStep, 2);  // no estimate possible: held
  EXPECT_DOUBLE_EQ(c.proposal(), 1e-3);
  // After a step an event shortened (a departure 2.5e-6 s into a step of 1e-3 s), the next
  // ends where the shortened one would have, whatever the tiny step's estimate says...
  c.land_on(1e-3);
  c.accepted(2.5e-6, false, 1e-8, 2);
  c.reached(2.5e-6);
  EXPECT_NEAR(c.take(2.5e-6, 1), 1e-3 - 2.5e-6, 1e-18);
  // ... except after an impact, whose impulse step comes first.
  c.land_on(1e-3);
  c.ramp_from(1e-5);
  EXPECT_DOUBLE_EQ(c.take(2.5e-6, 1), 1e-5);
}

namespace {

// The ODE as a TransientProblem, one unknown, for the stepper.
class TransientOde final : public solver::TransientProblem {
 public:
  explicit TransientOde(Transient ode) : ode_(ode), J_(fem::CscMatrix::from_couplings(1, {{0}})) {}
  Eigen::VectorXd initial_state() override { return Eigen::VectorXd::Constant(1, ode_.y0); }
  fem::CscMatrix& matrix() override { return J_; }
  solver::FlowSpace flow_space() const override { throw std::logic_error("an ODE has no flow"); }
  bool start_step(const solver::TimeState& ts, const solver::SolutionLevels& levels) override {
    ts_ = ts, levels_ = &levels;
    return false;
  }
  void constrain(Eigen::VectorXd&) const override {}
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) override {
    const auto a = ts_.bdf().a;
    const double t = ts_.next_time();
    F.resize(1);
    F[0] = (a[0] * x[0] + a[1] * levels_->now[0] + a[2] * levels_->before[0]) / ts_.dt - ode_.f(t, x[0]);
    if (J) J->set_zero(), J->add(0, 0, a[0] / ts_.dt + ode_.k);
  }
  bool accept(Eigen::VectorXd&) override { return false; }
  double relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd&, bool) const override { return std::abs(e[0]); }
  std::vector<solver::Column> columns() const override { return {{"y"}}; }
  std::vector<double> observe(const Eigen::VectorXd& x) override {
    error_ = std::max(error_, std::abs(x[0] - ode_.exact(ts_.next_time())));
    steps_.push_back(ts_.dt);
    return {x[0]};
  }
  double max_error() const { return error_; }
  const std::vector<double>& steps() const { return steps_; }

 private:
  Transient ode_;
  fem::CscMatrix J_;
  solver::TimeState ts_;
  const solver::SolutionLevels* levels_ = nullptr;
  double error_ = 0;
  std::vector<double> steps_;
};

solver::StepperSettings adaptive_settings(double tol, double end = 1) {
  solver::StepperSettings s;
  s.dt = 1e-4, s.end = end;
  s.newton = {1e-12, 1e-12, 10};
  s.adaptive = {true, tol, 1e-7, 0.05};
  return s;
}

}  // namespace

TEST(AdaptiveSteps, TheGlobalErrorFallsAsTheToleranceToTheTwoThirds) {
  std::vector<double> errors, steps;
  for (double tol : {1e-4, 1.25e-5, 1.5625e-6}) {
    TransientOde ode{Transient{}};
    solver::TimeStepper stepper(ode, adaptive_settings(tol));
    stepper.run(false);
    const auto st = stepper.statistics();
    errors.push_back(ode.max_error()), steps.push_back(st.steps);
    std::printf("[ measured ] tol %.3e: %d steps (%d taken again), max |y - y_exact| %.3e\n", tol, st.steps,
                st.error_rejections, ode.max_error());
    // The steps follow the solution: short in the transient e^{-40t}, long once it has decayed.
    const auto& dt = ode.steps();
    EXPECT_LT(dt[5], 0.2 * *std::max_element(dt.begin() + dt.size() / 2, dt.end()));
    EXPECT_LT(st.error_rejections, st.steps / 10);
    EXPECT_EQ(st.error_floor_steps, 0);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double p = std::log(errors[k - 1] / errors[k]) / std::log(8.0), q = std::log(steps[k] / steps[k - 1]) / std::log(8.0);
    std::printf("[ measured ] error ~ tol^%.3f, steps ~ tol^-%.3f\n", p, q);
    EXPECT_NEAR(p, 2.0 / 3, 0.12);
    EXPECT_NEAR(q, 1.0 / 3, 0.08);
  }
}

TEST(AdaptiveSteps, ARestartFromACheckpointRepeatsTheUninterruptedRun) {
  const auto dir = std::filesystem::temp_directory_path() / "valvefsi_adaptive_restart";
  std::filesystem::create_directories(dir);
  auto settings = adaptive_settings(1e-5, 0.5);
  settings.checkpoint_every = 7, settings.checkpoint = dir / "checkpoint.bin";
  TransientOde straight{Transient{}};
  solver::TimeStepper(straight, settings).run(false);
  TransientOde part{Transient{}};
  solver::TimeStepper first(part, settings);
  testsupport::StopAfter stop(0.2);
  first.set_stop_criterion(stop);
  first.run(false);
  TransientOde rest{Transient{}};
  solver::TimeStepper(rest, settings).run(true);
  std::vector<double> joined = part.steps();
  joined.insert(joined.end(), rest.steps().begin(), rest.steps().end());
  std::printf("[ measured ] %zu steps straight; %zu + %zu stopped and restarted\n", straight.steps().size(),
              part.steps().size(), rest.steps().size());
  ASSERT_EQ(joined.size(), straight.steps().size());
  for (std::size_t k = 0; k < joined.size(); ++k) ASSERT_EQ(joined[k], straight.steps()[k]) << "step " << k + 1;
  EXPECT_EQ(std::max(part.max_error(), rest.max_error()), straight.max_error());
}
