// Times the Navier–Stokes assembly of a case's mesh (residual with and without the Jacobian)
// on 1 and on N threads, and checks that the sums are the same to the last bit. A benchmark
// that prints figures, not a test: run it alone on the machine.
//
//   build/apps/bench/valvefsi_bench_assembly CASE.toml [--threads N] [--seconds S] [--set key=value ...]

#include "apps/case/case_config.hpp"
#include "apps/case_mesh.hpp"
#include "fem/block_layout.hpp"
#include "fem/csc_matrix.hpp"
#include "fem/threads.hpp"
#include "fem/umfpack_lu.hpp"
#include "physics/navier_stokes.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace valvefsi;

namespace {

// A smooth flow with some of everything (shear, swirl, a pressure gradient), the same at every
// run, and its earlier levels slightly different, so that every term of the kernel is nonzero.
Eigen::VectorXd state(const physics::TaylorHoodSpace& space, const mesh::Mesh& mesh, int n, double shift) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const Eigen::Vector2d p = 100 * mesh.nodes[i];
    x[space.velocity(i, 0)] = std::sin(p.y() + shift) + 0.3 * std::cos(p.x());
    x[space.velocity(i, 1)] = 0.5 * std::cos(p.x() + p.y() + shift);
    if (space.is_vertex(i)) x[space.pressure(i)] = p.x() - 0.2 * p.y() * p.y();
  }
  return x;
}

struct Timing {
  double residual_ms = 0, jacobian_ms = 0;
  Eigen::VectorXd F;
  std::vector<double> J;
};

// Repeats each assembly for about `seconds`, reports the mean.
Timing time_assembly(const physics::NavierStokes& ns, const Eigen::VectorXd& x, fem::CscMatrix& J, double seconds) {
  using clock = std::chrono::steady_clock;
  Timing t;
  Eigen::VectorXd F(x.size());
  const auto mean_ms = [&](bool jacobian) {
    int reps = 0;
    const auto t0 = clock::now();
    double elapsed = 0;
    while (elapsed < seconds || reps < 3) {
      F.setZero();
      if (jacobian) J.set_zero();
      ns.add(x, F, jacobian ? &J : nullptr);
      ++reps;
      elapsed = std::chrono::duration<double>(clock::now() - t0).count();
    }
    return 1e3 * elapsed / reps;
  };
  t.residual_ms = mean_ms(false);
  t.jacobian_ms = mean_ms(true);
  t.F = F;
  t.J = J.values();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CASE.toml [--threads N] [--seconds S] [--set key=value ...]\n", argv[0]);
    return 2;
  }
  int threads = fem::default_thread_count();
  double seconds = 5;
  std::vector<std::string> sets;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--set")) sets.push_back(argv[i + 1]);
    else return std::fprintf(stderr, "bench_assembly: unknown argument %s\n", argv[i]), 2;
  }
  const auto config = cases::read_case(argv[1], sets);
  const mesh::Mesh mesh = app::build_case_mesh(config);
  fem::BlockLayout layout;
  const physics::TaylorHoodSpace space(mesh, layout);
  const physics::FluidProperties fluid{config.fluid.density, config.fluid.viscosity, config.fluid.supg};
  physics::NavierStokes ns(space, fluid);
  const int n = layout.total();
  const Eigen::VectorXd x = state(space, mesh, n, 0), x1 = state(space, mesh, n, 0.01), x2 = state(space, mesh, n, 0.02);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * mesh.num_nodes());
  for (int i = 0; i < mesh.num_nodes(); ++i) w[2 * i + 1] = 1e-3 * std::sin(100 * mesh.nodes[i].x());
  physics::TimeLevels tl;
  tl.steady = false, tl.dt = 1e-3, tl.bdf = fem::bdf_coefficients(fem::BdfOrder::Two, 1e-3, 1e-3), tl.previous = &x1, tl.before_previous = &x2;
  ns.set_time_levels(tl);
  ns.set_mesh_velocity(&w);
  std::vector<std::vector<int>> groups;
  ns.add_couplings(groups);
  fem::CscMatrix J = fem::CscMatrix::from_couplings(n, groups);

  std::printf("%s: %d cells, %d unknowns, %lld matrix entries, SUPG %s\n", argv[1], mesh.num_cells(), n,
              static_cast<long long>(J.nonzeros()), fluid.streamline_stabilisation ? "on" : "off");
  // Rounds of 1 and N threads in turn, the fastest round of each kept: on a shared machine
  // the slow rounds are the neighbours', not the code's.
  Timing one, many;
  one.residual_ms = one.jacobian_ms = many.residual_ms = many.jacobian_ms = 1e300;
  for (int round = 0; round < 5; ++round)
    for (Timing* t : {&one, &many}) {
      fem::set_thread_count(t == &one ? 1 : threads);
      Timing r = time_assembly(ns, x, J, seconds / 5);
      r.residual_ms = std::min(r.residual_ms, t->residual_ms), r.jacobian_ms = std::min(r.jacobian_ms, t->jacobian_ms);
      *t = std::move(r);
    }
  // A modified-Newton iteration: a residual, then a solve on a held factorization, both timed.
  // Does a residual on N threads make the solve after it slower (caches, clock)?
  {
    fem::CscMatrix K = J;
    for (int i = 0; i < n; ++i) K.add(i, i, 1e3 * (1 + std::abs(K.values()[K.position(i, i)])));
    fem::UmfpackLu lu;
    lu.factorize(K);
    Eigen::VectorXd F(n);
    for (int t : {1, threads, 1, threads}) {
      fem::set_thread_count(t);
      double assembly = 0, solve = 0;
      const int reps = 200;
      for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        F.setZero();
        ns.add(x, F, nullptr);
        const auto t1 = std::chrono::steady_clock::now();
        const Eigen::VectorXd d = lu.solve(F);
        const auto t2 = std::chrono::steady_clock::now();
        assembly += std::chrono::duration<double>(t1 - t0).count(), solve += std::chrono::duration<double>(t2 - t1).count();
      }
      std::printf("residual on %d thread(s) then a solve: %.3f ms + %.3f ms\n", t, 1e3 * assembly / reps, 1e3 * solve / reps);
    }
  }
  const bool same_F = one.F.size() == many.F.size() && std::memcmp(one.F.data(), many.F.data(), sizeof(double) * n) == 0;
  const bool same_J = one.J == many.J;
  std::printf("| threads | residual [ms] | residual + Jacobian [ms] |\n|---|---|---|\n");
  std::printf("| 1 | %.3f | %.3f |\n| %d | %.3f | %.3f |\n", one.residual_ms, one.jacobian_ms, threads, many.residual_ms,
              many.jacobian_ms);
  const fem::CellPartition partition(mesh.cells, mesh.nodes, threads);
  std::printf("%d of %d cells on the border between threads (integrated twice)\n", partition.shared_cells(),
              mesh.num_cells());
  std::printf("speed-up on %d threads: residual %.2fx, residual + Jacobian %.2fx; sums bit-identical: F %s, J %s\n",
              threads, one.residual_ms / many.residual_ms, one.jacobian_ms / many.jacobian_ms, same_F ? "yes" : "NO",
              same_J ? "yes" : "NO");
  return same_F && same_J ? 0 : 1;
}
