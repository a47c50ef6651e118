#pragma once
// Internal to the case reader: TOML helpers and `Scope`, which reads typed values out of one
// table and names the dotted key in every error. The key declarations' fields
// (key_fields.hpp) read through it; not part of the case API.

#include "apps/case/case_config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace valvefsi::cases::detail {
// ---------------------------------------------------------------- formatting helpers

// Messages are printed as one line: control characters become spaces.
inline std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t' || c == '\v' || c == '\f') c = ' ';
  return s;
}

// Shortest text that reads back to the same double.
inline std::string fmt(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc{}) return std::to_string(v);
  return std::string(buf, end);
}

// A double as a TOML float literal (always with '.' or an exponent).
inline std::string toml_float(double v) {
  std::string s = fmt(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf/nan
  return s;
}

// "[x, y]". Appended piece by piece: GCC 12 warns falsely (-Wrestrict, PR 105329) on
// "literal" + std::string when this is inlined.
inline std::string fmt_point(const std::array<double, 2>& p) {
  std::string s = "[";
  s.append(fmt(p[0])).append(", ").append(fmt(p[1])).append("]");
  return s;
}

// A TOML basic string: double-quoted, escaped (also used to quote user text in messages).
inline std::string quote(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      r += '\\';
      r += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
      r += buf;
    } else {
      r += c;
    }
  }
  return r + "\"";
}

// A key as written in TOML: bare if it can be, else quoted.
inline std::string toml_key(std::string_view k) {
  bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
  return bare ? std::string(k) : quote(k);
}

inline std::string type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" for the closest candidate, if it is close enough.
template <class Range>
inline std::string did_you_mean(std::string_view word, const Range& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = std::string(c);
  }
  std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best.empty() || best_d > limit) return "";
  return " (did you mean '" + best + "'?)";
}

inline std::string trim(std::string_view s) {
  auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// ---------------------------------------------------------------- validation

// An enum value and its spelling in TOML.
template <class E, std::size_t N>
using Names = std::array<std::pair<std::string_view, E>, N>;

inline constexpr auto kMeshSources = std::to_array<std::pair<std::string_view, MeshSource>>({{"channel_cylinder", MeshSource::ChannelCylinder},
                                            {"file", MeshSource::File},
                                            {"valve_channel", MeshSource::ValveChannel},
                                            {"block_channel", MeshSource::BlockChannel},
                                            {"bileaflet_channel", MeshSource::BileafletChannel},
                                            {"geometry", MeshSource::Geometry},
                                            {"channel_cylinder_3d", MeshSource::ChannelCylinder3d}});
inline constexpr auto kBoundaryTypes = std::to_array<std::pair<std::string_view, BoundaryType>>({{"no_slip", BoundaryType::NoSlip},
                                                {"velocity", BoundaryType::Velocity},
                                                {"do_nothing", BoundaryType::DoNothing},
                                                {"pressure", BoundaryType::Pressure}});
inline constexpr auto kProfiles = std::to_array<std::pair<std::string_view, Profile>>({{"uniform", Profile::Uniform},
                                      {"parabolic", Profile::Parabolic}});
inline constexpr auto kTimeFunctions = std::to_array<std::pair<std::string_view, TimeFunction>>({{"constant", TimeFunction::Constant},
                                                {"sine", TimeFunction::Sine},
                                                {"ramp", TimeFunction::Ramp},
                                                {"aortic_pulse", TimeFunction::AorticPulse},
                                                {"systolic_pulse", TimeFunction::SystolicPulse},
                                                {"mitral_pulse", TimeFunction::MitralPulse}});
inline constexpr auto kMotionModels = std::to_array<std::pair<std::string_view, mesh::MotionModel>>({{"laplace", mesh::MotionModel::kLaplace},
                                            {"elasticity", mesh::MotionModel::kElasticity}});
inline constexpr auto kTransferMethods = std::to_array<std::pair<std::string_view, mesh::TransferMethod>>(
    {{"interpolation", mesh::TransferMethod::Interpolation},
     {"projection", mesh::TransferMethod::Projection},
     {"divergence_free_projection", mesh::TransferMethod::DivergenceFreeProjection}});
inline constexpr auto kCouplingModes = std::to_array<std::pair<std::string_view, CouplingConfig::Mode>>(
    {{"monolithic", CouplingConfig::Mode::Monolithic},
     {"explicit", CouplingConfig::Mode::Explicit},
     {"relaxed", CouplingConfig::Mode::Relaxed},
     {"derivative", CouplingConfig::Mode::Derivative}});
inline constexpr auto kTimeSchemes = std::to_array<std::pair<std::string_view, TimeScheme>>({{"steady", TimeScheme::Steady},
                                            {"backward_euler", TimeScheme::BackwardEuler},
                                            {"bdf2", TimeScheme::BDF2}});

template <class E, std::size_t N>
inline std::string_view name_of(E e, const Names<E, N>& names) {
  for (const auto& [n, v] : names)
    if (v == e) return n;
  return "?";
}

// Reads typed values out of one TOML table, naming dotted keys in its errors.
class Scope {
 public:
  Scope(const std::string& file, const std::set<std::string>& overridden, const toml::table& t,
        std::string path)
      : file_(file), overridden_(overridden), t_(t), path_(std::move(path)) {}

  const std::string& file() const { return file_; }  // the case file, as given
  const std::string& path() const { return path_; }
  const toml::table& table() const { return t_; }
  std::string full(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }

  [[noreturn]] void fail(std::string_view key, const std::string& reason) const {
    throw CaseError(file_, one_line(full(key)), one_line(reason));
  }

  bool has(std::string_view key) const { return t_.contains(key); }
  // The key's value came from --set (a message may then blame it rather than the file's).
  bool overridden(std::string_view key) const { return overridden_.count(full(key)) > 0; }

  // Rejects every entry that is neither an allowed key nor an allowed sub-table. `conditional`
  // lists keys that exist but are not allowed here, with the reason.
  void only(const std::vector<std::string_view>& keys, const std::vector<std::string_view>& tables = {},
            const std::vector<std::pair<std::string_view, std::string_view>>& conditional = {}) const {
    for (auto&& [k, node] : t_) {
      std::string_view key = k.str();
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      if (std::find(tables.begin(), tables.end(), key) != tables.end()) continue;
      for (const auto& [ck, why] : conditional)
        if (ck == key) fail(key, std::string(why));
      std::vector<std::string_view> all = keys;
      all.insert(all.end(), tables.begin(), tables.end());
      for (const auto& c : conditional) all.push_back(c.first);
      std::string what = node.is_table() ? "unknown table [" + full(key) + "]" : "unknown key";
      std::string from = overridden_.count(full(key)) ? " (from --set)" : "";
      fail(key, what + did_you_mean(key, all) + from);
    }
  }

  // The sub-table `key`, or nullopt if absent.
  std::optional<Scope> sub(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_table())
      fail(key, "expected a table [" + full(key) + "], got " + type_name(n->type()));
    return Scope(file_, overridden_, *n->as_table(), full(key));
  }

  // Reads a number (integers accepted) into `out` if present; `unit` is its SI unit, "" if
  // dimensionless.
  bool number(std::string_view key, double& out, std::string_view unit) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    out = to_number(*n, key, unit, "");
    return true;
  }

  bool integer(std::string_view key, int& out) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    if (auto v = n->as_integer()) {
      int64_t i = v->get();
      if (i < -1000000000 || i > 1000000000) fail(key, "integer out of range, got " + std::to_string(i));
      out = static_cast<int>(i);
      return true;
    }
    if (auto f = n->as_floating_point())
      fail(key, "expected an integer, got a floating-point number " + fmt(f->get()));
    fail(key, "expected an integer, got " + type_name(n->type()));
  }

  bool boolean(std::string_view key, bool& out) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    if (auto b = n->as_boolean()) {
      out = b->get();
      return true;
    }
    fail(key, "expected true or false, got " + type_name(n->type()));
  }

  bool string(std::string_view key, std::string& out) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    if (auto s = n->as_string()) {
      out = s->get();
      return true;
    }
    fail(key, "expected a string, got " + type_name(n->type()));
  }

  // ["a", "b", ...]
  bool strings(std::string_view key, std::vector<std::string>& out) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of strings [\"a\", \"b\"], got " + type_name(n->type()));
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto* v = a->get(i)->as_string();
      if (!v) fail(key, "entry " + std::to_string(i) + ": expected a string, got " + type_name(a->get(i)->type()));
      out.push_back(v->get());
    }
    return true;
  }

  template <class E, std::size_t N>
  bool enumeration(std::string_view key, E& out, const Names<E, N>& names) const {
    std::string s;
    if (!string(key, s)) return false;
    std::string allowed;
    std::vector<std::string_view> candidates;
    for (const auto& [n, v] : names) {
      if (n == s) {
        out = v;
        return true;
      }
      allowed += (allowed.empty() ? "" : ", ") + quote(n);
      candidates.push_back(n);
    }
    fail(key, "unknown value " + quote(s) + "; allowed: " + allowed + did_you_mean(s, candidates));
  }

  // [x, y]
  bool point(std::string_view key, std::array<double, 2>& out, std::string_view unit) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    out = to_point(*n, key, unit, "");
    return true;
  }

  // [t0, t1, ...]
  bool numbers(std::string_view key, std::vector<double>& out, std::string_view unit) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers [a, b, ...], got " + type_name(n->type()));
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(to_number(*a->get(i), key, unit, "entry " + std::to_string(i) + ": "));
    return true;
  }

  // [[x, y], ...]
  bool points(std::string_view key, std::vector<std::array<double, 2>>& out,
              std::string_view unit) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of points [[x, y], ...], got " + type_name(n->type()));
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(to_point(*a->get(i), key, unit, "point " + std::to_string(i) + ": "));
    return true;
  }

  // [[x, y, z], ...]
  bool points3(std::string_view key, std::vector<std::array<double, 3>>& out, std::string_view unit) const {
    const toml::node* n = t_.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of points [[x, y, z], ...], got " + type_name(n->type()));
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(to_point3(*a->get(i), key, unit, "point " + std::to_string(i) + ": "));
    return true;
  }

 private:
  double to_number(const toml::node& n, std::string_view key, std::string_view unit,
                   const std::string& where) const {
    double v = 0;
    if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
      v = f->get();
      if (!std::isfinite(v)) fail(key, where + "must be a finite number, got " + fmt(v));
    } else if (auto s = n.as_string()) {
      const std::string& text = s->get();
      std::string t = trim(text);
      char* endp = nullptr;
      std::strtod(t.c_str(), &endp);
      bool numeric_start = !t.empty() && endp != t.c_str();
      if (numeric_start)
        fail(key, where + (unit.empty() ? std::string("expected a plain number (dimensionless)")
                                        : "expected a number in SI units (" + std::string(unit) +
                                              ")") +
                      ", got the string " + quote(text) + "; write the bare number, no quotes or units");
      fail(key, where + "expected a number, got a string " + quote(text));
    } else {
      fail(key, where + "expected a number, got " + type_name(n.type()));
    }
    return v;
  }

  std::array<double, 2> to_point(const toml::node& n, std::string_view key, std::string_view unit,
                                 const std::string& where) const {
    const toml::array* a = n.as_array();
    if (!a) fail(key, where + "expected a point [x, y], got " + type_name(n.type()));
    if (a->size() != 2)
      fail(key, where + "expected a point [x, y] of 2 numbers, got an array of " +
                    std::to_string(a->size()));
    return {to_number(*a->get(0), key, unit, where + "x: "),
            to_number(*a->get(1), key, unit, where + "y: ")};
  }

  std::array<double, 3> to_point3(const toml::node& n, std::string_view key, std::string_view unit,
                                  const std::string& where) const {
    const toml::array* a = n.as_array();
    if (!a) fail(key, where + "expected a point [x, y, z], got " + type_name(n.type()));
    if (a->size() != 3)
      fail(key, where + "expected a point [x, y, z] of 3 numbers, got an array of " + std::to_string(a->size()));
    return {to_number(*a->get(0), key, unit, where + "x: "), to_number(*a->get(1), key, unit, where + "y: "),
            to_number(*a->get(2), key, unit, where + "z: ")};
  }

  const std::string& file_;
  const std::set<std::string>& overridden_;
  const toml::table& t_;
  std::string path_;
};

}  // namespace valvefsi::cases::detail
