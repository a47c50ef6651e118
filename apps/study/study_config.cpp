// Reading a study file (see study.hpp for its keys).
#include "apps/case/case_config.hpp"
#include "apps/study/study.hpp"

#include <toml++/toml.h>

#include <set>
#include <thread>

namespace valvefsi::app {
namespace {

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw cases::CaseError(file, key, why);
  }
  double number(const toml::node& n, const std::string& key) const {
    if (auto i = n.as_integer()) return double(i->get());
    if (auto f = n.as_floating_point()) return f->get();
    fail(key, "expected a number");
  }
  std::vector<std::string> strings(const toml::table& t, const std::string& k, const std::string& key) const {
    std::vector<std::string> out;
    const toml::node* n = t.get(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of strings");
    for (const auto& e : *a) {
      if (!e.is_string()) fail(key, "expected an array of strings");
      out.push_back(e.as_string()->get());
    }
    return out;
  }
  std::vector<double> numbers(const toml::table& t, const std::string& k, const std::string& key) const {
    std::vector<double> out;
    const toml::node* n = t.get(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers");
    for (const auto& e : *a) out.push_back(number(e, key));
    return out;
  }
  void only(const toml::table& t, const std::string& path, const std::set<std::string>& keys) const {
    for (auto&& [k, v] : t)
      if (!keys.count(std::string(k.str()))) fail(path + "." + std::string(k.str()), "unknown key");
  }
};

}  // namespace

StudyConfig read_study(const std::filesystem::path& file) {
  const Reader r{file.string()};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw cases::CaseError(file.string(), "", "no such study file");
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw cases::CaseError(file.string(), long(e.source().begin.line), long(e.source().begin.column),
                           "TOML syntax error: " + std::string(e.description()));
  }
  for (auto&& [k, v] : root)
    if (k.str() != "study" && k.str() != "family") r.fail(std::string(k.str()), "unknown table (expected [study], [[family]])");
  const toml::table* s = root["study"].as_table();
  if (!s) r.fail("study", "required table [study] is missing");
  r.only(*s, "study", {"case", "outputs", "set", "jobs", "curve", "curve_window"});
  StudyConfig c;
  c.file = file;
  const auto case_name = (*s)["case"].value<std::string>();
  if (!case_name) r.fail("study.case", "required key is missing (the case file, relative to the study file)");
  c.case_file = std::filesystem::path(*case_name);
  if (c.case_file.is_relative()) c.case_file = file.parent_path() / c.case_file;
  c.case_file = std::filesystem::absolute(c.case_file).lexically_normal();
  if (!std::filesystem::is_regular_file(c.case_file, ec)) r.fail("study.case", "case file not found: " + c.case_file.string());
  c.outputs = r.strings(*s, "outputs", "study.outputs");
  if (c.outputs.empty()) r.fail("study.outputs", "required: the summary.json keys to study, e.g. [\"theta_max_deg\"]");
  c.sets = r.strings(*s, "set", "study.set");
  c.jobs = int((*s)["jobs"].value<int64_t>().value_or(0));
  if (c.jobs < 0) r.fail("study.jobs", "must be >= 0 (0: the number of cores)");
  if (const auto one = (*s)["curve"].value<std::string>()) c.curves = {*one};
  else if (s->contains("curve")) c.curves = r.strings(*s, "curve", "study.curve");
  if (const toml::array* w = (*s)["curve_window"].as_array()) {
    // [t0, t1] or [[t0, t1], ...]
    std::vector<const toml::array*> pairs;
    if (!w->empty() && w->get(0)->is_array())
      for (const auto& e : *w) pairs.push_back(e.as_array());
    else
      pairs.push_back(w);
    c.curve_windows.clear();
    for (const toml::array* a : pairs) {
      if (!a || a->size() != 2) r.fail("study.curve_window", "expected [t0, t1] or a list of [t0, t1]");
      const double t0 = r.number(*a->get(0), "study.curve_window"), t1 = r.number(*a->get(1), "study.curve_window");
      if (!(t1 > t0)) r.fail("study.curve_window", "each window needs t1 > t0");
      c.curve_windows.push_back({t0, t1});
    }
  } else if (s->contains("curve_window")) {
    r.fail("study.curve_window", "expected [t0, t1] or a list of [t0, t1]");
  }
  const toml::array* fams = root["family"].as_array();
  if (!fams || fams->empty()) r.fail("family", "at least one [[family]] is required");
  std::set<std::string> names;
  for (std::size_t i = 0; i < fams->size(); ++i) {
    const std::string path = "family[" + std::to_string(i) + "]";
    const toml::table* f = fams->get(i)->as_table();
    if (!f) r.fail(path, "expected a table");
    r.only(*f, path, {"name", "parameter", "values", "spacing", "set", "formal_order"});
    StudyFamily fam;
    fam.name = (*f)["name"].value<std::string>().value_or("");
    if (fam.name.empty() || fam.name.find_first_of("/\\ ") != std::string::npos)
      r.fail(path + ".name", "required: a name without spaces or slashes");
    if (!names.insert(fam.name).second) r.fail(path + ".name", "duplicate family name '" + fam.name + "'");
    fam.parameter = (*f)["parameter"].value<std::string>().value_or("");
    if (fam.parameter.empty()) r.fail(path + ".parameter", "required: the case key the family varies, e.g. \"time.dt\"");
    fam.values = r.numbers(*f, "values", path + ".values");
    if (fam.values.size() < 3) r.fail(path + ".values", "at least three levels are needed for an observed order");
    fam.spacing = r.numbers(*f, "spacing", path + ".spacing");
    if (fam.spacing.empty()) fam.spacing = fam.values;
    if (fam.spacing.size() != fam.values.size()) r.fail(path + ".spacing", "needs one value per level");
    for (double h : fam.spacing)
      if (!(h > 0)) r.fail(path + ".spacing", "level sizes must be > 0");
    fam.sets = r.strings(*f, "set", path + ".set");
    if (const toml::node* p = f->get("formal_order")) {
      fam.formal_order = r.number(*p, path + ".formal_order");
      if (!(fam.formal_order > 0)) r.fail(path + ".formal_order", "must be > 0 (the scheme's order, e.g. 2 for BDF2)");
    }
    c.families.push_back(fam);
  }
  return c;
}

}  // namespace valvefsi::app
