#pragma once
// A Navier–Stokes problem on a mesh with Dirichlet data everywhere, assembled the way the
// application does (models summed, then Dirichlet rows), for verification tests.

#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "physics/navier_stokes.hpp"

#include <functional>

namespace valvefsi::testsupport {

struct FlowProblem {
  mesh::Mesh mesh;
  fem::BlockLayout layout;
  physics::TaylorHoodSpace space;
  physics::NavierStokes ns;
  fem::DirichletConditions bc;
  fem::CscMatrix J;

  FlowProblem(mesh::Mesh m, physics::FluidProperties fluid)
      : mesh(std::move(m)), space(mesh, layout), ns(space, fluid) {
    std::vector<std::vector<int>> groups;
    ns.add_couplings(groups);
    J = fem::CscMatrix::from_couplings(layout.total(), groups);
  }

  // Velocity = g on every boundary node; pressure pinned to p at the first vertex.
  void set_dirichlet(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& g,
                     const std::function<double(const Eigen::Vector2d&)>& p) {
    bc.clear();
    for (const auto& [name, tag] : mesh.group_tags)
      for (int node : mesh.nodes_on(tag)) {
        const Eigen::Vector2d v = g(mesh.nodes[node]);
        bc.add(space.velocity(node, 0), v[0]);
        bc.add(space.velocity(node, 1), v[1]);
      }
    const int n0 = mesh.cells[0][0];
    bc.add(space.pressure(n0), p(mesh.nodes[n0]));
  }

  fem::AssembleFn assembler() {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* Jm) {
      F.setZero(x.size());
      if (Jm) Jm->set_zero();
      ns.add(x, F, Jm);
      bc.apply(x, F, Jm);
    };
  }
};

}  // namespace valvefsi::testsupport
