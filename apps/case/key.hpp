#pragma once
// Internal to the case reader: the declaration of a case key, after deal.II's
// ParameterHandler::declare_entry. One Key holds everything about one key of one table:
// its name, where CaseConfig stores it (a Field), unit, range, whether it is required, where
// it applies, and its row of cases/KEYS.md. The reader (key_table.hpp: read_table), the
// resolved-case writer (write_table) and the KEYS.md generator (keys_doc.cpp) all work from
// these declarations, so a key is written down once. Rules between keys that no single
// declaration can state stay as code beside the declarations (case_reader.cpp, *_sections.cpp).

#include "apps/case/toml_scope.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace valvefsi::cases::detail {

// The values a number or an integer may take; the default allows any.
struct Range {
  std::optional<double> lo = {}, hi = {};
  bool lo_open = false, hi_open = false;
  bool separate = false;         // lo and hi get a message each ("must be > 0", "must be < 1")
  std::string_view phrase = "";  // said instead of the bounds: "1 or 2"
  std::string_view note = "";    // said after them: "(0: never remesh)"
};

constexpr Range greater_than(double lo) { return {.lo = lo, .lo_open = true}; }
constexpr Range at_least(double lo) { return {.lo = lo}; }
constexpr Range kPositive = greater_than(0);
// `brackets` is the interval's two brackets, "[]", "[)", "(]" or "()".
constexpr Range interval(double lo, double hi, std::string_view brackets) {
  return {.lo = lo, .hi = hi, .lo_open = brackets[0] == '(', .hi_open = brackets[1] == ')'};
}

// Physical ranges, generous: they refuse values no model here is meant for (1e300, and what a
// slip of the exponent gives) when the case is read, instead of a run failing on them. The
// reasons are the keys' `allowed` text in KEYS.md.
constexpr Range kSpeed = interval(-100, 100, "[]");       // m/s
constexpr Range kPressure = interval(-1e6, 1e6, "[]");    // Pa
constexpr std::string_view kSpeedReason =
    "up to 100 m/s either way: the flow is incompressible (Mach 0.3 in air; a valve's jets reach 6 m/s)";
constexpr std::string_view kPressureReason =
    "up to 1e6 Pa either way (10 bar; the heart's pressures are below 4e4 Pa)";
// A length that is not one of the generated meshes' own (those are in [1e-6, 100] m,
// mesh_keys.cpp): at most 100 m too. Open-ended, a depth or an orifice of 1e300 m passed and gave
// volumes of 1e299 ml (scripts/mutation_campaign.py).
constexpr Range kLength = interval(0, 100, "(]");  // m
constexpr std::string_view kLengthReason = "at most 100 m, as every length of the generated meshes (no channel here is near 100 m)";

// The reason a value is outside `r` ("must be > 0, got -1"), or "" if it is inside; `shown`
// is the value as the message prints it.
std::string range_violation(const Range& r, double v, const std::string& shown);
// The range as KEYS.md's "allowed" column writes it ("> 0", "[0, 1)"); "" for any value.
std::string range_text(const Range& r);
// The shortest %g text that reads back as v, with a short exponent (0.0002 for 2e-04, 5e-5 for
// 5e-05, 1 for 1.0): KEYS.md's numbers and the schema's bounds (a long form such as
// 9.9999999999999995e-07 Taplo 0.9 rounds to a neighbour of the bound).
std::string shortest_number(double v);

// What the TOML value is, for KEYS.md's "type" column.
enum class Kind { Number, Integer, Boolean, String, Path, Choice, Point, Points, Points3, Numbers, Strings };
std::string_view kind_name(Kind k);

template <class S>
struct Key;

// Where a key lives in the struct S of its table, and how its TOML value maps onto it.
// Made by the adapters of key_fields.hpp from a member pointer.
template <class S>
struct Field {
  Kind kind;
  // Reads the key from `s` into `out`, checking its type and range; false if it is absent.
  bool (*read)(const Scope& s, const Key<S>& k, S& out);
  // The stored value as TOML ("0.05", "[0.2, 0.2]", "\"bdf2\""); "" when there is none.
  std::string (*toml)(const S& in);
  // A choice's names; nullptr for other kinds.
  std::vector<std::string_view> (*names)() = nullptr;
  std::string_view label = "";  // Kind::Path: what the file is, for "... not found"
};

// KEYS.md's row of a key beyond what the declaration says by itself.
struct KeyDoc {
  std::string_view meaning;
  std::string_view allowed = "";   // cross-key rules, after the range or the choices
  std::string_view fallback = "";  // the default when it is not a value: "the box length"
  std::string_view type = "";      // replaces the kind's name: "[dx, dy]"
};

template <class S>
struct Key {
  std::string_view name;  // within its table
  Field<S> field;
  std::string_view unit = "";  // SI unit, "" if dimensionless
  Range range = {};
  // Non-empty: the key is required wherever it applies, and this is the message if missing.
  std::string_view missing = "";
  // Why the key does not apply to this case ("" where it does; nullptr: it always does). The
  // reader rejects it with that reason; the writer leaves it out.
  std::string (*applies)(const S& table, const CaseConfig& c) = nullptr;
  // A rule on the value as soon as it is read: the reason it is wrong, or "".
  std::string (*check)(const S& table, const CaseConfig& c) = nullptr;
  // The resolved case leaves the key out at its default (a default that means "not given").
  bool omit_default = false;
  KeyDoc doc = {};
  RestartRule restart = RestartRule::Fixed;  // how a restart may change it
};

// Keys documented together under one paragraph of KEYS.md.
template <class S>
struct Group {
  std::string_view prose;  // before the group's table; "" for none
  std::span<const Key<S>> keys;
};

// A name that is not a key of the table although it may look like one, and why.
struct Refusal {
  std::string_view name, reason;
};

// One TOML table of a case: its keys, and its section of KEYS.md.
template <class S>
struct Table {
  std::string_view heading;  // KEYS.md's heading line: "## [fluid] (req)"
  std::string_view prose;    // the paragraphs under it
  std::span<const Group<S>> groups;
  std::span<const std::string_view> tables = {};  // sub-tables allowed inside it
  std::span<const Refusal> refused = {};
};

}  // namespace valvefsi::cases::detail
