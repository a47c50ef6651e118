// The keys of [boundary.NAME] and [boundary.NAME.closed_phase], with their sections of
// cases/KEYS.md. Which keys a boundary takes follows from its type and time function (the
// `applies` rules below); the rules between values: boundary_sections.cpp.
#include "apps/case/case_keys.hpp"
#include "apps/case/key_fields.hpp"

#include <cmath>
#include <initializer_list>

namespace valvefsi::cases::detail {
namespace {

using B = BoundaryConfig;
using TF = TimeFunction;

// ---------------------------------------------------------------- where a key applies

std::string velocity_only(const B& b) {
  if (b.type == BoundaryType::Velocity) return "";
  if (b.type == BoundaryType::Pressure) return "not used on a pressure boundary (its traction is -p(t) n)";
  return "only allowed on a velocity boundary (type = \"velocity\"), this one is " + quote(name_of(b.type, kBoundaryTypes));
}
// A velocity or a pressure: the boundaries driven by a time function.
std::string driven(const B& b) { return b.type == BoundaryType::Pressure ? "" : velocity_only(b); }

constexpr std::string_view kNotWithPulse =
    "not used with time_function = \"aortic_pulse\" (the pulse gives the velocity itself: pulse_mean, "
    "pulse_amplitude, period, start_time)";
// "only allowed with time_function = ..." unless `b` has one of `allowed`.
std::string only_with(const B& b, std::initializer_list<TF> allowed, std::string_view names) {
  for (TF f : allowed)
    if (b.time_function == f) return "";
  return "only allowed with time_function = " + std::string(names);
}

std::string on_velocity(const B& b, const CaseConfig&) { return velocity_only(b); }
// The in-plane vectors of a 2D inlet; a 3D inlet is a plane face (solver/flow_problem_3d.hpp).
std::string on_velocity_2d(const B& b, const CaseConfig& c) {
  if (three_dimensional(c))
    return "not in a 3D case (the flow enters along the inlet's inward normal; a parabolic profile spans the inlet's "
           "bounding rectangle)";
  return velocity_only(b);
}
std::string on_driven(const B& b, const CaseConfig&) { return driven(b); }
std::string on_open(const B& b, const CaseConfig&) {
  const bool open = b.type == BoundaryType::DoNothing || b.type == BoundaryType::Pressure;
  return open ? "" : "only allowed on a do_nothing or pressure boundary";
}
std::string on_pressure(const B& b, const CaseConfig&) {
  return b.type == BoundaryType::Pressure ? "" : "only allowed on a pressure boundary (type = \"pressure\")";
}
std::string with_peak(const B& b, const CaseConfig&) {
  if (std::string why = velocity_only(b); !why.empty()) return why;
  return b.time_function == TF::AorticPulse ? std::string(kNotWithPulse) : "";
}
std::string with_time_scale(const B& b, const CaseConfig&) {
  if (std::string why = driven(b); !why.empty()) return why;
  if (b.time_function == TF::AorticPulse) return std::string(kNotWithPulse);
  if (b.time_function == TF::MitralPulse) return "not used with time_function = \"mitral_pulse\" (period and durations)";
  if (b.time_function == TF::SystolicPulse)
    return "not used with time_function = \"systolic_pulse\" (period and durations)";
  return "";
}
std::string with_period(const B& b, const CaseConfig&) {
  if (std::string why = driven(b); !why.empty()) return why;
  return only_with(b, {TF::AorticPulse, TF::SystolicPulse, TF::MitralPulse},
                   "\"aortic_pulse\", \"systolic_pulse\" or \"mitral_pulse\"");
}
std::string with_aortic(const B& b, const CaseConfig&) {
  if (std::string why = velocity_only(b); !why.empty()) return why;
  return only_with(b, {TF::AorticPulse}, "\"aortic_pulse\"");
}
std::string with_systolic(const B& b, const CaseConfig&) {
  if (std::string why = driven(b); !why.empty()) return why;
  return only_with(b, {TF::SystolicPulse}, "\"systolic_pulse\"");
}
std::string with_backflow(const B& b, const CaseConfig&) {
  if (std::string why = driven(b); !why.empty()) return why;
  return only_with(b, {TF::SystolicPulse, TF::MitralPulse}, "\"systolic_pulse\" or \"mitral_pulse\"");
}
std::string with_mitral(const B& b, const CaseConfig&) {
  if (std::string why = driven(b); !why.empty()) return why;
  return only_with(b, {TF::MitralPulse}, "\"mitral_pulse\"");
}

// A duration [s] of a waveform.
template <auto M>
constexpr Key<B> duration(std::string_view name, Range range, std::string (*applies)(const B&, const CaseConfig&),
                          KeyDoc doc) {
  return {.name = name, .field = number<M>(), .unit = "s", .range = range, .applies = applies, .doc = doc};
}

// ---------------------------------------------------------------- the keys, by group

constexpr Key<B> kTypeKeys[] = {
    {.name = "type",
     .field = choice<&B::type, kBoundaryTypes>(),
     .missing = "required key is missing",
     .doc = {.meaning = "u = 0; prescribed velocity; natural outflow (zero traction); prescribed pressure (traction "
                        "−p(t) n, `physics/boundary_pressure.hpp`)."}},
};

constexpr Key<B> kPressureKeys[] = {
    {.name = "pressure",
     .field = number<&B::pressure>(),
     .unit = "Pa",
     .range = kPressure,
     .missing = "required key is missing on a pressure boundary",
     .applies = on_pressure,
     .doc = {.meaning = "The amplitude of p(t).", .allowed = kPressureReason}},
};

constexpr Key<B> kOpenKeys[] = {
    {.name = "backflow_stabilisation",
     .field = number<&B::backflow_stabilisation>(),
     .range = {.lo = 0, .hi = 1, .note = "(1 cancels the kinetic energy backflow brings in)"},
     .applies = on_open,
     .doc = {.meaning = "β of the directional do-nothing condition: the traction β (ρ/2) min(u·n, 0) u replaces zero "
                        "where flow comes back in, removing the kinetic energy it carries in (β = 1: all of it). "
                        "Outflow is unaffected. Needed when an open boundary sees backflow at moderate Reynolds "
                        "numbers (`aortic_rigid_ch7_water.toml`)."}},
};

constexpr Key<B> kVelocityKeys[] = {
    // First: where the keys below apply depends on it.
    {.name = "time_function",
     .field = choice<&B::time_function, kTimeFunctions>(),
     .applies = on_driven,
     .check = [](const B& b, const CaseConfig&) -> std::string {
       if (b.type != BoundaryType::Pressure || b.time_function != TF::AorticPulse) return "";
       return "\"aortic_pulse\" is a velocity waveform (eq. VIII.12); a pressure takes \"constant\", \"sine\", "
              "\"ramp\" or \"systolic_pulse\"";
     },
     .doc = {.meaning = "f(t) = 1; sin(pi t / T); (1 - cos(pi t / T)) / 2 for t < T, then 1; the thesis's flow pulse "
                        "(below); a physiological aortic pulse (below); a mitral E/A pulse (below).",
             .allowed = "not `\"aortic_pulse\"` on a pressure boundary"}},
    {.name = "profile",
     .field = choice<&B::profile, kProfiles>(),
     .applies = on_velocity,
     .doc = {.meaning = "shape(x) = 1, or 4 s (1 - s) with s the position of x projected on the segment below; in 3D "
                        "16 s (1 - s) r (1 - r), s and r the position of x across the inlet's bounding rectangle "
                        "(an axis-aligned plane face: Schäfer–Turek 3D's 16 U y z (H - y)(H - z) / H^4)."}},
    {.name = "peak_velocity",
     .field = number<&B::peak_velocity>(),
     .unit = "m/s",
     .range = kSpeed,
     .missing = "required key is missing on a velocity boundary",
     .applies = with_peak,
     .doc = {.meaning = "Peak (not mean) speed; for a parabola the mean is 2/3 of it.",
             .allowed = "negative reverses the flow; not with `\"aortic_pulse\"`; up to 100 m/s either way: the flow "
                        "is incompressible (Mach 0.3 in air; a valve's jets reach 6 m/s)"}},
    {.name = "direction",
     .field = point<&B::direction>(),
     .applies = on_velocity_2d,
     .check = [](const B& b, const CaseConfig&) -> std::string {
       if (std::hypot(b.direction[0], b.direction[1]) > 0) return "";
       return std::string("must be a nonzero vector, got ").append(fmt_point(b.direction));
     },
     .doc = {.meaning = "Flow direction.", .allowed = "nonzero; normalised on reading", .type = "[dx, dy]"}},
    {.name = "profile_from",
     .field = point<&B::profile_from>(),
     .unit = "m",
     .applies = on_velocity_2d,
     .doc = {.meaning = "Segment end where the parabola vanishes.",
             .allowed = "differs from `profile_to` (parabolic); both ends in the mesh's extent, and the boundary's "
                        "nodes on the segment (the parabola is clamped to zero beyond it)"}},
    {.name = "profile_to",
     .field = point<&B::profile_to>(),
     .unit = "m",
     .applies = on_velocity_2d,
     .doc = {.meaning = "Other end of that segment.", .allowed = "as `profile_from`"}},
    duration<&B::time_scale>("time_scale", kPositive, with_time_scale,
                             {.meaning = "T above.", .allowed = "not with the three pulses"}),
    duration<&B::period>("period", kPositive, with_period,
                         {.meaning = "Cycle length of the three pulses below (the aortic pulse's T_p; TU/e: 2.45).",
                          .allowed = "with the three pulses only, and required with them",
                          .fallback = "**req** with a pulse"}),
};

constexpr Key<B> kAorticKeys[] = {
    {.name = "pulse_mean",
     .field = number<&B::pulse_mean>(),
     .unit = "m/s",
     .range = kSpeed,
     .missing = "required key is missing with time_function = \"aortic_pulse\"",
     .applies = with_aortic,
     .doc = {.meaning = "u_mean (TU/e: 0.04).", .allowed = kSpeedReason}},
    {.name = "pulse_amplitude",
     .field = number<&B::pulse_amplitude>(),
     .unit = "m/s",
     .range = kSpeed,
     .missing = "required key is missing with time_function = \"aortic_pulse\"",
     .applies = with_aortic,
     .doc = {.meaning = "u_ampl (TU/e: 0.11); the peak is mean + amplitude.", .allowed = kSpeedReason}},
    {.name = "start_time",
     .field = number<&B::start_time>(),
     .unit = "s",
     .applies = with_aortic,
     .doc = {.meaning = "Phase of the pulse at the run's t = 0 (TU/e: 2.05, where u = 0, so run time = the thesis's "
                        "shifted time t').",
             .allowed = "in [0, period): a phase (another value is the same phase whole periods away; a huge one "
                        "swallows t: start_time + t = start_time, and the pulse stood still)"}},
};

constexpr Key<B> kSystolicKeys[] = {
    duration<&B::systole_duration>("systole_duration", kPositive, with_systolic,
                                   {.meaning = "Forward flow, peaking at its middle."}),
    duration<&B::backflow_duration>(
        "backflow_duration", at_least(0), with_backflow,
        {.meaning = "The closing backflow (after systole, or after the mitral pulse's A wave).",
         .allowed = "systole_duration + backflow_duration <= period (mitral: a_end + backflow_duration <= period)",
         .fallback = "`0.05` (`0` with `\"mitral_pulse\"`)"}),
    {.name = "backflow_fraction",
     .field = number<&B::backflow_fraction>(),
     .range = interval(0, 10, "[]"),
     .applies = with_backflow,
     .doc = {.meaning = "Its peak, as a fraction of `peak_velocity`.",
             .fallback = "`0.1` (`0` with `\"mitral_pulse\"`)"}},
};

constexpr Key<B> kMitralKeys[] = {
    duration<&B::e_duration>("e_duration", kPositive, with_mitral,
                             {.meaning = "The E wave (early filling), peaking at its middle."}),
    duration<&B::a_start>("a_start", at_least(0), with_mitral,
                          {.meaning = "When the A wave (atrial contraction) starts.", .allowed = ">= e_duration"}),
    duration<&B::a_duration>("a_duration", kPositive, with_mitral,
                             {.meaning = "Its length.", .allowed = "a_start + a_duration <= period"}),
    {.name = "a_fraction",
     .field = number<&B::a_fraction>(),
     .range = interval(0, 10, "[]"),
     .applies = with_mitral,
     .doc = {.meaning = "Its peak over the E wave's."}},
};

constexpr Group<B> kBoundaryGroups[] = {
    {"", kTypeKeys},
    {R"md(
On a `pressure` boundary the traction (−pI + μ∇u) n = −p(t) n is prescribed, with p(t) =
`pressure` × f(t), f the `time_function` below (`"constant"`, `"sine"`, `"ramp"` or
`"systolic_pulse"`, with their keys; not `"aortic_pulse"`, a velocity waveform). The velocity is
free, so a pressure difference drives the flow both ways. A valve can then close, and its
leakage is a result; a velocity inlet would prescribe it.
`history.csv`'s `inflow_velocity` is then the mean velocity through the inlet.
)md",
     kPressureKeys},
    {"On a `do_nothing` or `pressure` boundary one more key is allowed:", kOpenKeys},
    {R"md(
The remaining keys are only allowed when `type = "velocity"`, but for `time_function` and the
keys of its waveform, which a `pressure` boundary takes too. The velocity is
`peak_velocity * shape(x) * f(t) * direction`.
)md",
     kVelocityKeys},
    {R"md(
With `time_function = "aortic_pulse"` the velocity is `shape(x) u(t) direction`, with u(t) the
thesis's eq. VIII.12 in m/s, and `peak_velocity` and `time_scale` are not allowed:
u = mean + amplitude sin(2π τ / 0.74) for τ < 0.37, else mean + (amplitude / 2)
sin(2π (τ + 0.26) / 1.26), where τ = ((start_time + t) mod period) / period.
)md",
     kAorticKeys},
    {R"md(
With `time_function = "systolic_pulse"` (an analytic physiological aortic inflow, for the
ch. XI case, whose waveform the thesis shows only as a figure), with τ = t mod period:
f = sin(π τ / systole_duration) during systole; then a short backflow at closure,
f = −backflow_fraction sin(π (τ − systole_duration) / backflow_duration); then 0 (diastole).
The velocity is `peak_velocity * shape(x) * f(t) * direction`. The two backflow keys serve the
mitral pulse too.
)md",
     kSystolicKeys},
    {R"md(
With `time_function = "mitral_pulse"` (an analytic mitral inflow, for the bileaflet valve in
the expanding conduit), with τ = t mod period:

- the E wave, f = sin(π τ / e_duration) for τ < e_duration;
- the A wave, f = a_fraction sin(π (τ − a_start) / a_duration) for a_start ≤ τ < a_start + a_duration;
- 0 in between (diastasis) and after (systole), but for
- an optional closing backflow after the A wave, f = −backflow_fraction sin(π (τ − a_end) /
  backflow_duration), a_end = a_start + a_duration (none by default: `backflow_duration` and
  `backflow_fraction`, above, are 0 unless given, and a_end + backflow_duration <= period).

Its integral over a period is (2/π)(e_duration + a_fraction a_duration − backflow_fraction backflow_duration)
(`test_inflow_waveforms`).
)md",
     kMitralKeys},
};
constexpr std::string_view kBoundaryTables[] = {"closed_phase"};

// ---------------------------------------------------------------- [boundary.NAME.closed_phase]

using CP = ClosedPhaseConfig;
constexpr Key<CP> kClosedPhaseKeys[] = {
    {.name = "start",
     .field = number<&CP::start>(),
     .unit = "s",
     .missing = "required key is missing (s into each period)",
     .doc = {.meaning = "When the inlet turns into a pressure boundary, in each period.",
             .allowed = ">= the end of the velocity waveform (systole_duration + backflow_duration, or a_start + "
                        "a_duration + backflow_duration)"}},
    {.name = "back_pressure",
     .field = number<&CP::back_pressure>(),
     .unit = "Pa",
     .range = kPressure,
     .missing = "required key is missing [Pa]",
     .doc = {.meaning = "The outlet's pressure above the inlet's on the plateau (positive closes the valve).",
             .allowed = kPressureReason}},
    {.name = "ramp",
     .field = number<&CP::ramp>(),
     .unit = "s",
     .range = kPositive,
     .doc = {.meaning = "The rise after `start` and the fall before the period's end.",
             .allowed = "start + 2 ramp <= period"}},
};
constexpr Group<CP> kClosedPhaseGroups[] = {{"", kClosedPhaseKeys}};

}  // namespace

constexpr Table<BoundaryConfig> kBoundaryTable = {.heading = "## [boundary.NAME] (at least one)", .prose = R"md(
`NAME` is a physical group of the mesh. With the channel_cylinder mesh every one of `inlet`,
`outlet`, `walls`, `cylinder` needs a table, and no other name is allowed; with the
valve_channel mesh `inlet` (a uniform `velocity` along [1, 0]; with a [beam] leaflet also a
`pressure`), `outlet` (`do_nothing`) and `wall` (`no_slip`); with the bileaflet_channel mesh
the same three, its inlet a `velocity` (any profile) or a `pressure`. Names that are not
bare TOML keys are quoted: `[boundary."inflow ring"]`.
)md",
                                                  .groups = kBoundaryGroups,
                                                  .tables = kBoundaryTables};

constexpr Table<ClosedPhaseConfig> kClosedPhaseTable = {.heading = "### [boundary.NAME.closed_phase]", .prose = R"md(
The valve's closed phase, for a velocity inlet with `"systolic_pulse"` or `"mitral_pulse"`
(the bileaflet valve only, so far). From `start` (into each period) to the period's end the
inlet is a **pressure boundary** instead of a velocity inlet: the traction −p n with
p(t) = −back_pressure · r(t), relative to the zero-traction outlet. r rises from 0 to 1 as
(1 − cos(π s))/2, s = (τ − start)/ramp, and falls back the same way over the last `ramp`
before the period's end, so the velocity inlet takes over again at zero pressure. The
velocity waveform gives the forward flow (and, with its backflow, the closure); the back
pressure holds the valve shut, and the leakage through its gaps is then a result of the run
(`inflow_velocity` in `history.csv`, `leakage_volume_ml` in `summary.json`). While it is a
pressure boundary the inlet takes the outlet's `backflow_stabilisation`: the leakage jets
reach it with eddies flowing back in.
)md",
                                                        .groups = kClosedPhaseGroups};

}  // namespace valvefsi::cases::detail
