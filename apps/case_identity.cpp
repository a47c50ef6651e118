#include "apps/case_identity.hpp"

#include <map>

#ifndef VALVEFSI_VERSION
#define VALVEFSI_VERSION "unknown"
#endif

namespace valvefsi::app {

std::string program_version() { return VALVEFSI_VERSION; }

void CaseIdentity::save(solver::CheckpointWriter& w) const {
  auto& s = w.section("case", 1);
  s.put(version_).put(std::int64_t(settings_.size()));
  for (const auto& c : settings_) s.put(c.key).put(c.value).put(int(c.rule));
}

namespace {
struct Recorded {
  std::string version;
  std::map<std::string, std::string> values;
};

Recorded recorded(const solver::CheckpointReader& r) {
  const std::string file = r.file().string();
  if (!r.has("case"))
    throw solver::CheckpointError(file + ": checkpoint records no case settings (written by an earlier version); "
                                         "run the case again without --restart");
  auto s = r.section("case", 1);
  Recorded rec;
  rec.version = s.text();
  for (std::int64_t k = 0, n = s.integer(); k < n; ++k) {
    std::string key = s.text(), value = s.text();
    s.integer();  // the rule it had then: today's declaration decides
    rec.values.emplace(std::move(key), std::move(value));
  }
  s.finish();
  return rec;
}
}  // namespace

void CaseIdentity::check(const solver::CheckpointReader& r, bool force) const {
  const std::string file = r.file().string();
  const Recorded rec = recorded(r);
  if (rec.version != version_ && !force)
    throw solver::CheckpointError(file + ": checkpoint written by valvefsi " + rec.version + ", this is " + version_ +
                                  "; add --force to continue it with this version");
  auto differs = [&](const std::string& key, const std::string& then, const std::string& now, cases::RestartRule rule) {
    if (then == now || rule == cases::RestartRule::Free) return;
    if (rule == cases::RestartRule::Fixed)
      throw solver::CheckpointError(file + ": checkpoint was written for another mesh or case: " + key + " = " + then +
                                    " there, " + now + " here (a restart may change the end time and the output "
                                    "cadence; the time step and Newton's settings with --force)");
    if (!force)
      throw solver::CheckpointError(file + ": checkpoint written with " + key + " = " + then + ", the case now has " +
                                    now + "; add --force to continue it so");
  };
  std::map<std::string, bool> seen;
  for (const auto& c : settings_) {
    const auto it = rec.values.find(c.key);
    differs(c.key, it == rec.values.end() ? "(none)" : it->second, c.value, c.rule);
    seen[c.key] = true;
  }
  for (const auto& [key, value] : rec.values)
    if (!seen.count(key)) differs(key, value, "(none)", cases::RestartRule::Fixed);
}

}  // namespace valvefsi::app
