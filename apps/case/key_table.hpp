#pragma once
// Internal to the case reader: a table's keys read and written from their declarations.

#include "apps/case/key.hpp"

#include <ostream>
#include <utility>
#include <vector>

namespace valvefsi::cases::detail {

template <class S>
std::vector<std::string_view> key_names(const Table<S>& t) {
  std::vector<std::string_view> names;
  for (const auto& g : t.groups)
    for (const auto& k : g.keys) names.push_back(k.name);
  return names;
}

// Rejects every entry of the table that is neither a declared key nor a sub-table, naming a
// refused name's reason, else the closest key.
template <class S>
void reject_unknown(const Scope& s, const Table<S>& t) {
  std::vector<std::pair<std::string_view, std::string_view>> refused;
  for (const Refusal& r : t.refused) refused.emplace_back(r.name, r.reason);
  s.only(key_names(t), {t.tables.begin(), t.tables.end()}, refused);
}

template <class S>
std::string why_not(const Key<S>& k, const S& table, const CaseConfig& c) {
  return k.applies ? k.applies(table, c) : "";
}

// One key: rejected where it does not apply, required where it does and is declared so.
template <class S>
void read_key(const Scope& s, const Key<S>& k, S& out, const CaseConfig& c) {
  const std::string reason = why_not(k, out, c);
  if (!s.has(k.name)) {
    if (!reason.empty() || k.missing.empty()) return;
    // A missing choice lists what it could be.
    std::string one_of;
    if (k.field.names)
      for (std::string_view n : k.field.names()) one_of += (one_of.empty() ? " (one of " : ", ") + quote(n);
    s.fail(k.name, std::string(k.missing) + one_of + (one_of.empty() ? "" : ")"));
  }
  if (!reason.empty()) s.fail(k.name, reason);
  k.field.read(s, k, out);
  if (k.check)
    if (std::string wrong = k.check(out, c); !wrong.empty()) s.fail(k.name, wrong);
}

// Reads the declared keys in the order they are declared (a key that decides where others
// apply, such as a boundary's type, is declared before them).
template <class S>
void read_keys(const Scope& s, const Table<S>& t, S& out, const CaseConfig& c) {
  for (const auto& g : t.groups)
    for (const auto& k : g.keys) read_key(s, k, out, c);
}

template <class S>
void read_table(const Scope& s, const Table<S>& t, S& out, const CaseConfig& c) {
  reject_unknown(s, t);
  read_keys(s, t, out, c);
}

// f(key, value as TOML) for every key the resolved case writes: those that apply and have a
// value (not one left out at its default).
template <class S, class F>
void for_each_written(const Table<S>& t, const S& in, const CaseConfig& c, F&& f) {
  for (const auto& g : t.groups)
    for (const auto& k : g.keys) {
      if (!why_not(k, in, c).empty()) continue;
      const std::string text = k.field.toml(in);
      if (text.empty() || (k.omit_default && text == k.field.toml(S{}))) continue;
      f(k, text);
    }
}

// Writes "key = value" for every key the resolved case writes, a number's unit as a comment.
// The caller writes the [header].
template <class S>
void write_table(std::ostream& o, const Table<S>& t, const S& in, const CaseConfig& c) {
  for_each_written(t, in, c, [&](const Key<S>& k, const std::string& text) {
    o << k.name << " = " << text;
    if (k.field.kind == Kind::Number && !k.unit.empty()) o << "  # " << k.unit;
    o << "\n";
  });
}

}  // namespace valvefsi::cases::detail
