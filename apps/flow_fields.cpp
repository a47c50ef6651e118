#include "apps/flow_fields.hpp"

#include "apps/io/pvd_collection.hpp"

#include "apps/io/vtu_writer.hpp"

#include <cstdio>

namespace valvefsi::app {

namespace {
// Either space: the velocity's components at every node, the P1 pressure (linear along each
// edge, as VTK draws it) at the vertices and interpolated to the mid nodes.
template <class Space>
std::string write_fields(const std::filesystem::path& dir, int step, const Space& space, const Eigen::VectorXd& x) {
  const auto& mesh = space.mesh();
  const int d = Space::dim;
  std::vector<double> u(d * mesh.num_nodes()), p(mesh.num_nodes(), 0.0);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    for (int k = 0; k < d; ++k) u[d * i + k] = x[space.velocity(i, k)];
    if (space.is_vertex(i)) p[i] = x[space.pressure(i)];
  }
  p = io::interpolate_vertex_field_to_mid_nodes(mesh, std::move(p));
  char name[64];
  std::snprintf(name, sizeof name, "fields_%06d.vtu", step);
  io::write_vtu(dir / name, mesh, {io::NodalField{"velocity", d, std::move(u)}, io::NodalField{"pressure", 1, std::move(p)}});
  return name;
}
}  // namespace

std::string write_flow_fields(const std::filesystem::path& dir, int step, const solver::FlowSpace& space,
                              const Eigen::VectorXd& x) {
  return std::visit([&](const auto* V) { return write_fields(dir, step, *V, x); }, space);
}

FieldSeries::FieldSeries(std::filesystem::path dir) : dir_(std::move(dir)) {}
FieldSeries::~FieldSeries() = default;

void FieldSeries::write(int step, double time, const solver::FlowSpace& space, const Eigen::VectorXd& x) {
  if (!pvd_) {
    pvd_ = std::make_unique<io::PvdCollection>(dir_ / "fields.pvd");
    for (const auto& [t, f] : files_) pvd_->add(t, f);
  }
  files_.emplace_back(time, write_flow_fields(dir_, step, space, x));
  pvd_->add(time, files_.back().second);
}

}  // namespace valvefsi::app
