// The checkpoint fuzz harness reads sections with its own copy of each loader
// (tests/fuzz/checkpoint_sections.hpp); this holds that copy to the checkpoints the program
// writes today, for every problem kind: a section the table lacks, or has under another
// version, or reads differently (something left unread or read past the end), fails here
// instead of leaving the fuzzer stuck at a version check.

#include "solver/checkpoint.hpp"
#include "solver/mesh_section.hpp"
#include "tests/fuzz/checkpoint_sections.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace valvefsi;
using namespace valvefsi::testsupport;

namespace {

// The sections of a fresh checkpoint of `case_file` (a few steps on a coarse mesh).
std::set<std::string> check_sections(const std::string& case_name, const std::vector<std::string>& sets) {
  const fs::path out = scratch(case_name) / "out";
  const Result r = run_case(kCasesDir / (case_name + ".toml"), out, sets);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const solver::CheckpointReader reader(out / "checkpoint.bin");
  std::map<std::string, const fuzz::CheckpointSection*> table;
  for (const auto& s : fuzz::checkpoint_sections()) table[s.name] = &s;
  std::set<std::string> seen;
  for (const auto& [name, version] : reader.contents()) {
    seen.insert(name);
    if (name == "mesh") {  // read by the program's own loader in the harness
      EXPECT_NO_THROW(solver::load_mesh_section(reader)) << case_name;
      continue;
    }
    const auto it = table.find(name);
    if (it == table.end()) {
      ADD_FAILURE() << case_name << ": section '" << name << "' (version " << version
                    << ") is not in tests/fuzz/checkpoint_sections.hpp";
      continue;
    }
    EXPECT_EQ(it->second->version, version) << case_name << ": section '" << name << "'";
    if (it->second->version != version) continue;
    solver::SectionReader s = reader.section(name, version);
    EXPECT_NO_THROW(it->second->read(s)) << case_name << ": section '" << name << "' read differently";
  }
  return seen;
}

}  // namespace

TEST(Checkpoint, TheFuzzHarnessReadsEverySectionTheProgramWrites) {
  std::set<std::string> all;
  auto add = [&](const std::set<std::string>& s) { all.insert(s.begin(), s.end()); };
  std::vector<std::string> flow = coarse_mesh();
  flow.insert(flow.end(), {"time.end=0.02", "time.dt=0.01"});
  add(check_sections("cylinder_2d3", flow));
  // One leaflet with its periodicity criterion (its section), two bodies, a beam.
  add(check_sections("tue_validation", {"mesh.size_scale=3", "time.dt=0.005", "time.end=0.01",
                                        "time.until_periodic=0.05"}));
  add(check_sections("bileaflet_2d_straight", {"mesh.size_scale=2", "time.end=0.002"}));
  add(check_sections("flexible_leaflet_ch11", {"mesh.size_scale=8", "time.end=0.002"}));
  // And no entry of the table is for a section no run writes any more.
  for (const auto& s : fuzz::checkpoint_sections())
    EXPECT_TRUE(all.count(s.name)) << "tests/fuzz/checkpoint_sections.hpp reads '" << s.name
                                   << "', which no checkpoint of these runs has";
}
