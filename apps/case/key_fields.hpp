#pragma once
// Internal to the case reader: the Fields of key declarations, made from member pointers.
// number<&FluidConfig::density>() reads a TOML number into that member (checking the key's
// range) and writes it back as a TOML float; the kind of TOML value follows from the
// adapter, the member's struct from the pointer.

#include "apps/case/key.hpp"

#include <filesystem>
#include <optional>
#include <type_traits>

namespace valvefsi::cases::detail {

template <class P>
struct MemberTraits;
template <class S, class T>
struct MemberTraits<T S::*> {
  using Object = S;
};
// The struct that member pointer M points into.
template <auto M>
using ObjectOf = typename MemberTraits<decltype(M)>::Object;

template <class S>
void check_range(const Scope& s, const Key<S>& k, double v, const std::string& shown) {
  if (std::string why = range_violation(k.range, v, shown); !why.empty()) s.fail(k.name, why);
}

template <class T>
std::string join(const std::vector<T>& items, std::string (*text)(const T&)) {
  std::string r = "[";
  for (std::size_t i = 0; i < items.size(); ++i) r += (i ? ", " : "") + text(items[i]);
  return r + "]";
}

inline std::string point_toml(const std::array<double, 2>& p) {
  std::string s = "[";  // appended, not "[" + ...: see fmt_point
  s.append(toml_float(p[0])).append(", ").append(toml_float(p[1])).append("]");
  return s;
}
inline std::string point3_toml(const std::array<double, 3>& p) {
  std::string s = "[";
  s.append(toml_float(p[0])).append(", ").append(toml_float(p[1])).append(", ").append(toml_float(p[2])).append("]");
  return s;
}
inline std::string float_toml(const double& v) { return toml_float(v); }
inline std::string string_toml(const std::string& v) { return quote(v); }

// ---------------------------------------------------------------- read and write, per kind

template <auto M>
bool read_number(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  double v = 0;
  if (!s.number(k.name, v, k.unit)) return false;
  check_range(s, k, v, fmt(v));
  out.*M = v;  // a double, or a std::optional<double> for a key without a default
  return true;
}

template <auto M>
std::string number_toml(const ObjectOf<M>& in) {
  const auto& v = in.*M;
  if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, std::optional<double>>)
    return v ? toml_float(*v) : "";
  else
    return toml_float(v);
}

template <auto M>
bool read_integer(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  int v = 0;
  if (!s.integer(k.name, v)) return false;
  check_range(s, k, v, std::to_string(v));
  out.*M = v;
  return true;
}

template <auto M>
bool read_boolean(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  return s.boolean(k.name, out.*M);
}

template <auto M>
bool read_string(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  return s.string(k.name, out.*M);
}

// A file named relative to the case file's folder (or absolute): stored absolute and
// normalised, and it must be a regular file (a folder or a device such as /dev/null exists,
// but is no mesh or URDF: "not found" would send the user looking in the wrong place).
template <auto M>
bool read_path(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  std::string f;
  if (!s.string(k.name, f)) return false;
  if (f.empty()) s.fail(k.name, "must not be empty");
  std::filesystem::path p(f);
  if (p.is_relative()) p = std::filesystem::path(s.file()).parent_path() / p;
  p = std::filesystem::absolute(p).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "dir/." normalises to "dir/"
  std::error_code ec;
  if (!std::filesystem::exists(p, ec))
    s.fail(k.name, std::string(k.field.label) + " not found: " + p.string() +
                       " (relative paths are taken from the case file's folder)");
  if (!std::filesystem::is_regular_file(p, ec))
    s.fail(k.name, std::string(k.field.label) + " is not a regular file: " + p.string() +
                       (std::filesystem::is_directory(p, ec) ? " (a folder)" : " (a device or other special file)"));
  out.*M = p;
  return true;
}

template <auto M, const auto& Names>
bool read_choice(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  return s.enumeration(k.name, out.*M, Names);
}

// A two-way switch: "must be "a" or "b", got ..." instead of the list of allowed values.
template <auto M, const auto& Names>
bool read_either(const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) {
  static_assert(std::size(Names) == 2);
  std::string word;
  if (!s.string(k.name, word)) return false;
  for (const auto& [name, value] : Names)
    if (name == word) {
      out.*M = value;
      return true;
    }
  s.fail(k.name, "must be " + quote(Names[0].first) + " or " + quote(Names[1].first) + ", got " + quote(word));
}

template <auto M, const auto& Names>
std::string choice_toml(const ObjectOf<M>& in) {
  return quote(name_of(in.*M, Names));
}

template <const auto& Names>
std::vector<std::string_view> choice_names() {
  std::vector<std::string_view> r;
  for (const auto& [name, value] : Names) r.push_back(name);
  return r;
}

// ---------------------------------------------------------------- the adapters

template <auto M>
constexpr Field<ObjectOf<M>> number() {
  return {Kind::Number, &read_number<M>, &number_toml<M>};
}

template <auto M>
constexpr Field<ObjectOf<M>> integer() {
  return {Kind::Integer, &read_integer<M>, [](const ObjectOf<M>& in) { return std::to_string(in.*M); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> boolean() {
  return {Kind::Boolean, &read_boolean<M>, [](const ObjectOf<M>& in) { return std::string(in.*M ? "true" : "false"); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> string() {
  return {Kind::String, &read_string<M>, [](const ObjectOf<M>& in) { return quote(in.*M); }};
}

// `label` names the file in the message when it does not exist: "mesh file".
template <auto M>
constexpr Field<ObjectOf<M>> path(std::string_view label) {
  return {Kind::Path, &read_path<M>, [](const ObjectOf<M>& in) { return quote((in.*M).string()); }, nullptr, label};
}

// One of the names of `Names`, a list of (name, value) pairs (toml_scope.hpp).
template <auto M, const auto& Names>
constexpr Field<ObjectOf<M>> choice() {
  return {Kind::Choice, &read_choice<M, Names>, &choice_toml<M, Names>, &choice_names<Names>};
}

template <auto M, const auto& Names>
constexpr Field<ObjectOf<M>> either() {
  return {Kind::Choice, &read_either<M, Names>, &choice_toml<M, Names>, &choice_names<Names>};
}

template <auto M>
constexpr Field<ObjectOf<M>> point() {
  return {Kind::Point,
          [](const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) { return s.point(k.name, out.*M, k.unit); },
          [](const ObjectOf<M>& in) { return point_toml(in.*M); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> points() {
  return {Kind::Points,
          [](const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) { return s.points(k.name, out.*M, k.unit); },
          [](const ObjectOf<M>& in) { return join(in.*M, &point_toml); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> points3() {
  return {Kind::Points3,
          [](const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) { return s.points3(k.name, out.*M, k.unit); },
          [](const ObjectOf<M>& in) { return join(in.*M, &point3_toml); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> numbers() {
  return {Kind::Numbers,
          [](const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) { return s.numbers(k.name, out.*M, k.unit); },
          [](const ObjectOf<M>& in) { return join(in.*M, &float_toml); }};
}

template <auto M>
constexpr Field<ObjectOf<M>> strings() {
  return {Kind::Strings,
          [](const Scope& s, const Key<ObjectOf<M>>& k, ObjectOf<M>& out) { return s.strings(k.name, out.*M); },
          [](const ObjectOf<M>& in) { return join(in.*M, &string_toml); }};
}

}  // namespace valvefsi::cases::detail
