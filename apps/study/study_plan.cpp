#include "apps/study/study_plan.hpp"

#include "apps/case/case_config.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace valvefsi::app {
namespace fs = std::filesystem;
namespace {

std::string hex_hash(const std::string& s) {
  // FNV-1a, 64 bit: stable across builds (std::hash is not).
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return std::string(b).substr(0, 10);
}

}  // namespace

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  return b;
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool completed(const fs::path& dir) {
  return read_text(dir / "summary.json").find("\"status\": \"completed\"") != std::string::npos;
}

Plan plan_runs(const StudyConfig& study, const fs::path& out) {
  std::vector<std::pair<cases::CaseConfig, fs::path>> existing;
  std::error_code ec;
  if (fs::is_directory(out / "runs", ec))
    for (const auto& e : fs::directory_iterator(out / "runs")) {
      try {
        auto c = cases::read_case(e.path() / "case.toml");
        c.file.clear(), c.name.clear();
        existing.emplace_back(std::move(c), e.path());
      } catch (const std::exception&) {  // not a run folder, or not readable: ignored
      }
    }
  Plan plan;
  std::map<std::string, std::size_t> by_id;
  for (const auto& fam : study.families)
    for (std::size_t k = 0; k < fam.values.size(); ++k) {
      std::vector<std::string> sets = study.sets;
      sets.insert(sets.end(), fam.sets.begin(), fam.sets.end());
      sets.push_back(fam.parameter + "=" + number_text(fam.values[k]));
      const auto config = cases::read_case(study.case_file, sets);
      const std::string id = hex_hash(cases::to_toml(config));
      auto [it, fresh] = by_id.emplace(id, plan.runs.size());
      if (fresh) {
        Run r;
        r.id = id, r.label = fam.name + "_" + number_text(fam.values[k]), r.sets = sets;
        r.dir = out / "runs" / (r.label + "_" + id);
        cases::CaseConfig key = config;
        key.file.clear(), key.name.clear();
        for (const auto& [c, dir] : existing)
          if (c == key) r.dir = dir;
        plan.runs.push_back(r);
      }
      plan.levels[fam.name].push_back({it->second, fam.values[k], fam.spacing[k]});
    }
  return plan;
}

}  // namespace valvefsi::app
