#pragma once
// One time step of a flow as ParaView output: DIR/fields_NNNNNN.vtu with the P2 velocity and
// the P1 pressure (interpolated to the mid-edge nodes) on the mesh as it is now (for a moving
// mesh: its current positions), of triangles or tetrahedra.

#include "solver/transient_problem.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::io {
class PvdCollection;
}

namespace valvefsi::app {

// Returns the file name written (relative to dir), for the .pvd collection.
std::string write_flow_fields(const std::filesystem::path& dir, int step, const solver::FlowSpace& space,
                              const Eigen::VectorXd& x);

// The VTU files of a run and their fields.pvd, across restarts: the (time, file) list is what
// a checkpoint saves (files()); the collection is rewritten from it at the first write.
class FieldSeries {
 public:
  explicit FieldSeries(std::filesystem::path dir);
  ~FieldSeries();
  std::vector<std::pair<double, std::string>>& files() { return files_; }
  const std::vector<std::pair<double, std::string>>& files() const { return files_; }
  void write(int step, double time, const solver::FlowSpace& space, const Eigen::VectorXd& x);

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> files_;
  std::unique_ptr<io::PvdCollection> pvd_;
};

}  // namespace valvefsi::app
