#pragma once
// The fields of a run for ParaView: fields_NNNNNN.vtu (velocity and pressure on the mesh as
// it is at that step) for the initial state, every `every` steps and the last step, listed
// in fields.pvd. The list of files written is kept across a restart (checkpoint section
// "fields").

#include "apps/flow_fields.hpp"
#include "solver/observer.hpp"

namespace valvefsi::app {

class FieldObserver final : public solver::StepObserver {
 public:
  FieldObserver(std::filesystem::path out, int every) : series_(std::move(out)), every_(every) {}
  void observed(const solver::StepRecord& r) override;
  void save(solver::CheckpointWriter& w) const override;
  void load(const solver::CheckpointReader& r) override;

 private:
  FieldSeries series_;
  int every_;
};

}  // namespace valvefsi::app
