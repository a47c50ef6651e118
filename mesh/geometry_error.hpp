#pragma once
// A generated mesh's parameter that cannot be meshed, named: the field of the geometry struct
// (which the case file's key of the same name fills) and why. Each generator checks its
// parameters with these before Gmsh sees them: on some (coordinates near 1e300, a fillet that
// ends past the outlet) Gmsh aborts the process (an rtree assertion, SIGABRT) or throws from
// inside its OpenMP meshing loop (std::terminate), neither of which a caller can catch.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace valvefsi::mesh {

class GeometryError : public std::runtime_error {
 public:
  // what(): "WHAT: PARAMETER REASON", e.g. "valve_channel: h_far must be <= channel_height ...".
  GeometryError(const std::string& what, const std::string& parameter, const std::string& reason)
      : std::runtime_error(what + ": " + parameter + " " + reason), parameter_(parameter), reason_(reason) {}
  const std::string& parameter() const { return parameter_; }
  // "must be ..., got V": the parameter's own message, without the generator or its name.
  const std::string& reason() const { return reason_; }

 private:
  std::string parameter_, reason_;
};

// v for the reasons above: the shortest text that reads back as v ("0.02", "1e+300"), as the
// case file would write it, but 6 digits for a computed value (0.180998, not 0.18099751242241782).
inline std::string geometry_number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc{} && end - buf <= 12) return std::string(buf, end);
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Throws GeometryError unless 0 < v (or 0 <= v) and v is finite.
inline void require_positive(const std::string& what, const char* name, double v, bool zero_allowed = false) {
  if (std::isfinite(v) && (v > 0 || (zero_allowed && v == 0))) return;
  throw GeometryError(what, name, std::string(zero_allowed ? "must be >= 0" : "must be > 0") + " and finite, got " +
                                      geometry_number(v));
}

// Throws GeometryError unless the element size h is at most `width`, the channel's: a coarser
// size leaves no cell across it, and Gmsh then inverts curved cells or meets a degenerate front.
inline void require_size_within(const std::string& what, const char* name, double h, const char* width_name,
                                double width) {
  if (h <= width) return;
  throw GeometryError(what, name, "must be <= " + std::string(width_name) + " (" + geometry_number(width) +
                                      " m: one cell across the channel at least), got " + geometry_number(h));
}

}  // namespace valvefsi::mesh
