#pragma once
// Every checkpoint section as its loader reads it, for the checkpoint fuzz harness
// (fuzz_checkpoint.cpp), which cannot build the parts themselves: they need a whole run.
// Copies of the loaders drift when a part changes its layout (this table once asked for
// version 1 of "time" and "step_control" after both had moved to 2, so the fuzzer never got past
// their version check on a real checkpoint): the ctest
// Checkpoint.TheFuzzHarnessReadsEverySectionTheProgramWrites reads fresh checkpoints of every
// problem kind with it and fails on a section missing here, of another version, or read
// differently. The mesh section is read by the program's own solver::load_mesh_section.
//
// Loaders: solver/time_stepper.cpp (TimeStepper::restore), solver/flow_problem.cpp,
// solver/rigid_bodies_problem.cpp, solver/flexible_leaflet_problem.cpp, solver/periodic_state.cpp
// (their load), apps/case_identity.cpp (recorded), apps/output/field_observer.cpp and
// series_recorder.cpp (their load).

#include "solver/checkpoint.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace valvefsi::fuzz {

struct CheckpointSection {
  const char* name;
  int version;
  std::function<void(solver::SectionReader&)> read;  // everything up to and including finish()
};

inline const std::vector<CheckpointSection>& checkpoint_sections() {
  using solver::SectionReader;
  static const std::vector<CheckpointSection> all = {
      {"time", 4,
       [](SectionReader& s) {
         s.integer(), s.real(), s.real(), s.flag();
         s.real(), s.real(), s.integer(), s.integer(), s.real(), s.integer(), s.finish();
       }},
      {"step_control", 6,
       [](SectionReader& s) {
         s.real(), s.integer(), s.integer(), s.flag(), s.real(), s.real(), s.real(), s.real(), s.real(), s.finish();
       }},
      {"levels", 2, [](SectionReader& s) { s.vector(), s.vector(), s.vector(), s.finish(); }},
      {"counters", 3,
       [](SectionReader& s) {
         for (int k = 0; k < 8; ++k) s.integer();
         s.real(), s.real(), s.integer(), s.integer();
         s.real(), s.real(), s.real(), s.real(), s.real(), s.real(), s.real(), s.finish();
       }},
      {"factorization", 1,
       [](SectionReader& s) {
         const bool held = s.flag();
         s.real();
         if (held) s.reals();
         s.finish();
       }},
      {"flow_mesh", 1, [](SectionReader& s) { s.real(), s.finish(); }},
      {"rigid_bodies", 3,
       [](SectionReader& s) {
         s.vector(), s.reals(), s.reals(), s.flag();
         s.reals(), s.reals(), s.real(), s.reals(), s.integer();
         s.integer(), s.integer(), s.integer(), s.real(), s.real(), s.integer();
         s.reals(), s.finish();
       }},
      {"flexible_leaflet", 2,
       [](SectionReader& s) {
         const auto n = s.vector().size();  // the beam's segments (the loader knows them from its case)
         for (int k = 0; k < 4; ++k) s.vector();
         for (int k = 0; k < 4; ++k) {
           if (s.integer() != std::int64_t(n)) s.corrupt("a beam of another number of segments");
           std::vector<std::array<double, 2>> points(n);
           for (auto& p : points) p[0] = s.real(), p[1] = s.real();
         }
         s.integer(), s.integer(), s.real(), s.real(), s.integer();
         s.reals(), s.finish();
       }},
      {"periodic_state", 1, [](SectionReader& s) { s.reals(), s.reals(), s.reals(), s.flag(), s.finish(); }},
      {"case", 1,
       [](SectionReader& s) {
         s.text();
         for (std::int64_t k = 0, n = s.integer(); k < n; ++k) s.text(), s.text(), s.integer();
         s.finish();
       }},
      {"fields", 1,
       [](SectionReader& s) {
         for (std::int64_t k = 0, n = s.integer(); k < n; ++k) s.real(), s.text();
         s.finish();
       }},
      {"series", 1, [](SectionReader& s) { s.rows(), s.finish(); }},
  };
  return all;
}

}  // namespace valvefsi::fuzz
