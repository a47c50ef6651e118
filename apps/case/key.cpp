// The words of a key's range, in the reader's messages and in KEYS.md.
#include "apps/case/key.hpp"

#include <cstdio>
#include <cstdlib>

namespace valvefsi::cases::detail {
namespace {

std::string lower_bound_text(const Range& r) { return (r.lo_open ? "> " : ">= ") + fmt(*r.lo); }
std::string upper_bound_text(const Range& r) { return (r.hi_open ? "< " : "<= ") + fmt(*r.hi); }
bool above_lower(const Range& r, double v) { return !r.lo || (r.lo_open ? v > *r.lo : v >= *r.lo); }
bool below_upper(const Range& r, double v) { return !r.hi || (r.hi_open ? v < *r.hi : v <= *r.hi); }

std::string interval_text(const Range& r) {
  std::string text = r.lo_open ? "(" : "[";  // appended: see fmt_point
  return text.append(fmt(*r.lo)).append(", ").append(fmt(*r.hi)).append(r.hi_open ? ")" : "]");
}

std::string violation(const Range& r, const std::string& bounds, const std::string& shown) {
  std::string why = "must be " + bounds;
  if (!r.note.empty()) why.append(" ").append(r.note);  // appended: see fmt_point
  return why + ", got " + shown;
}

}  // namespace

std::string range_violation(const Range& r, double v, const std::string& shown) {
  const bool low_ok = above_lower(r, v), high_ok = below_upper(r, v);
  if (low_ok && high_ok) return "";
  if (!r.phrase.empty()) return violation(r, std::string(r.phrase), shown);
  if (r.lo && r.hi && !r.separate) return violation(r, "in " + interval_text(r), shown);
  return violation(r, low_ok ? upper_bound_text(r) : lower_bound_text(r), shown);
}

std::string range_text(const Range& r) {
  if (!r.phrase.empty()) return std::string(r.phrase);
  if (r.lo && r.hi && !r.separate) return interval_text(r);
  std::string text = r.lo ? lower_bound_text(r) : "";
  if (r.hi) text += (text.empty() ? "" : ", ") + upper_bound_text(r);
  return text;
}

std::string shortest_number(double v) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string text = buf;
  for (const char* e : {"e-0", "e+0"})
    if (auto at = text.find(e); at != std::string::npos) text.erase(at + 2, 1);
  return text;
}

std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::Number: return "number";
    case Kind::Integer: return "integer";
    case Kind::Boolean: return "boolean";
    case Kind::String: return "string";
    case Kind::Path: return "string";
    case Kind::Choice: return "string";
    case Kind::Point: return "[x, y]";
    case Kind::Points: return "[[x, y], ...]";
    case Kind::Points3: return "[[x, y, z], ...]";
    case Kind::Numbers: return "[a, b, ...]";
    case Kind::Strings: return "[string, ...]";
  }
  return "?";
}

}  // namespace valvefsi::cases::detail
