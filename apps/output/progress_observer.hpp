#pragma once
// The progress line of a long run on stdout, every `every` steps, at a remesh and at the
// last step (io::ProgressLine: step, time, Newton iterations, residual, elapsed, time left,
// then the problem's note), and one line per step cut. A restart says where it starts.

#include "apps/io/progress_line.hpp"
#include "solver/observer.hpp"

#include <memory>

namespace valvefsi::app {

class ProgressObserver final : public solver::StepObserver {
 public:
  explicit ProgressObserver(int every) : every_(every) {}
  void started(const solver::RunStart& s) override;
  void observed(const solver::StepRecord& r) override;
  void cut(int step, double time, const std::string& reason, double dt) override;

 private:
  int every_;
  std::unique_ptr<io::ProgressLine> line_;
};

}  // namespace valvefsi::app
