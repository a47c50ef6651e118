#pragma once
// Restart checkpoint of a time-dependent run: everything needed to continue exactly as if
// the run had not stopped (both BDF2 time levels, the step sizes, the counters), plus a
// fingerprint of the mesh so a checkpoint is never applied to a different discretisation.

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::app {

struct Checkpoint {
  int step = 0;
  double time = 0, dt = 0, dt_previous = 0;
  int successes_since_cut = 0;
  double mesh_fingerprint = 0;
  long newton_iterations = 0, factorizations = 0, step_cuts = 0;
  long newton_backtracks = 0, fresh_retries = 0;  // NewtonReport's, summed (0 from a version-02 file)
  // apps/step_regrowth.hpp's state beside successes_since_cut (8 and 0 from version 02).
  int regrow_wait = 8, regrown = 0;
  double wall_seconds = 0;
  Eigen::VectorXd x, x_previous;
  std::vector<std::pair<double, std::string>> field_files;  // (time, VTU file) written so far
  std::vector<double> extra;  // run-specific state (a hinged run's body, mesh angle, series)
};

// The mesh a moving-body run uses is saved once per remesh, as dir/checkpoint_mesh_R.bin with
// R the remeshes so far, so that a checkpoint written later always finds its mesh complete.
std::filesystem::path checkpoint_mesh_file(const std::filesystem::path& dir, int remeshes);

// A moving-body run's checkpoint: saves the mesh in use first if it is not yet (save_mesh
// writes it, at its reference positions, to the file it is given; mesh_saved is then set),
// writes c to dir/checkpoint.bin, and only then removes the older meshes no checkpoint
// refers to any more.
void write_run_checkpoint(const std::filesystem::path& dir, const Checkpoint& c, int remeshes, bool& mesh_saved,
                          const std::function<void(const std::filesystem::path&)>& save_mesh);

// Written atomically (tmp + rename): a run killed while writing keeps the previous one.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
// Throws std::runtime_error naming the file if it is missing, truncated or not a checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace valvefsi::app
