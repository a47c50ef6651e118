#!/usr/bin/python3
"""TU/e validation report (REFERENCE.md §3) from the run folders of validation/tue/run.sh:

  OUT/tue_validation/               the primary geometric reading (three cycles)
  OUT/tue_validation_long_leaflet/  the alternative reading (optional)
  OUT/study/                        the convergence study (optional: the uncertainty column;
                                    another study folder with --study DIR)

writes OUT/angle.png (θ over the third cycle in shifted time, the second cycle dashed, the
TU/e and thesis peaks marked, the inflow pulse underneath) and OUT/report.md.

    /usr/bin/python3 validation/tue/report.py OUT [--study DIR]

The uncertainty column is Roache's GCI of the study's middle level (the shipped resolution),
per family, where the study finds the family in its asymptotic range (study.csv: monotone
levels, observed order within 25 % of the formal one). Where it does not, the column says so
and why (the study's verdict) instead of giving a band.
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

EXPERIMENT = (0.95, 85.5)  # t' [s], θ_max [deg]: TU/e CCD, third cycle
THESIS = (0.88, 93.2)      # Fluent, partitioned, third cycle

args = [a for a in sys.argv[1:]]
study_dir = None
if "--study" in args:
    k = args.index("--study")
    if k + 1 >= len(args):
        sys.exit("report.py: --study needs a folder")
    study_dir = Path(args[k + 1])
    del args[k:k + 2]
out = Path(args[0] if args else "validation/tue/out")
study_dir = study_dir or out / "study"
primary = out / "tue_validation"
alternative = out / "tue_validation_long_leaflet"


def load(run):
    if not (run / "summary.json").exists():
        return None, None
    s = json.load(open(run / "summary.json"))
    if s.get("status") != "completed":
        return None, None
    return s, np.genfromtxt(run / "history.csv", delimiter=",", names=True)


def uncertainty(study_rows, family, output):
    """Roache's GCI of the study's MIDDLE level (the shipped case's resolution): 1.25 |f1 − f2|
    r21^p / (r21^p − 1), absolute, where the study calls the family asymptotic; else u = None
    and the study's verdict. None if the family is missing."""
    for r in study_rows:
        if r["family"] == family and r["output"] == output:
            p, r21 = float(r["order"]), float(r["r21"])
            f1, f2 = float(r["f1"]), float(r["f2"])
            if r.get("asymptotic", "no") != "yes":
                return dict(u=None, p=p, f1=f1, f2=f2, note=r.get("verdict") or r["behaviour"])
            rp = r21 ** p
            return dict(u=1.25 * abs(f1 - f2) * rp / (rp - 1), p=p, f1=f1, f2=f2, ext=float(r["extrapolated"]),
                        note="GCI of the middle level")
    return None


s, h = load(primary)
if s is None:
    sys.exit(f"report.py: no completed run in {primary}")
sa, ha = load(alternative)
T, cycles = s["period"], s["cycles"]
t0 = (cycles - 1) * T

fig, ax = plt.subplots(figsize=(9, 5))
for data, summ, colour, name in ((h, s, "C0", "ValveFSI, 20 mm leaflet meshed (primary reading)"),
                                 (ha, sa, "C2", "ValveFSI, 22 mm leaflet closed at 27.5° (alternative)")):
    if data is None:
        continue
    t, th = data["time_s"], data["theta_deg"]
    last = (t >= t0 - 1e-9) & (t <= t0 + T + 1e-9)
    prev = (t >= t0 - T - 1e-9) & (t <= t0 + 1e-9)
    ax.plot(t[last] - t0, th[last], color=colour,
            label=f"{name}: max {summ['theta_max_deg']:.1f}° at {summ['t_theta_max']:.2f} s")
    ax.plot(t[prev] - (t0 - T), th[prev], color=colour, ls=":", lw=1, label="  the same, previous cycle")
ax.plot(*EXPERIMENT, "ks", ms=8, label=f"TU/e experiment, CCD: {EXPERIMENT[1]}° at {EXPERIMENT[0]} s")
ax.plot(*THESIS, "r^", ms=8, label=f"thesis, Fluent partitioned: {THESIS[1]}° at {THESIS[0]} s")
ax.set_xlabel("shifted time t' [s] (third cycle)")
ax.set_ylabel("leaflet angle θ [deg] from the downward vertical")
ax.set_xlim(0, T)
ax.grid(alpha=0.3)
u_ax = ax.twinx()
last = (h["time_s"] >= t0 - 1e-9)
u_ax.plot(h["time_s"][last] - t0, h["inflow_velocity_ms"][last], color="0.6", lw=0.8)
u_ax.set_ylabel("inflow velocity [m/s] (grey)", color="0.5")
u_ax.set_ylim(-0.05, 0.6)
ax.legend(fontsize=7.5, loc="upper right")
ax.set_title("TU/e rigid leaflet: third cycle (REFERENCE.md §3)", fontsize=10)
fig.tight_layout()
fig.savefig(out / "angle.png", dpi=120)

study_rows = list(csv.DictReader(open(study_dir / "study.csv"))) if (study_dir / "study.csv").exists() else []


def band(output):
    parts, notes, missing = [], [], []
    for fam in ("mesh", "time_step_bdf2"):
        u = uncertainty(study_rows, fam, output)
        if not u:
            continue
        if u["u"] is None:
            missing.append(fam)
            notes.append(f"{fam}: no GCI, {u['note']} (levels {u['f1']:.6g}, {u['f2']:.6g})")
        else:
            parts.append(u["u"])
            notes.append(f"{fam} ±{u['u']:.3g} (p = {u['p']:.2f}, {u['note']})")
    if not notes:
        return "(no study)", ""
    if missing:
        return "not asymptotic in " + " and ".join(missing), "; ".join(notes)
    return f"±{math.sqrt(sum(x * x for x in parts)):.2g}", "; ".join(notes)


u_theta, n_theta = band("theta_max_deg")
u_time, n_time = band("t_theta_max")
alt = lambda key, f: (f % sa[key]) if sa else "—"
lines = [
    "# TU/e rigid-leaflet validation",
    "",
    "Third cycle, shifted time t' (REFERENCE.md §3). Generated by `validation/tue/report.py` from",
    f"`{primary}`" + (f" and `{alternative}`" if sa else "") + ".",
    "",
    "| quantity | ValveFSI (primary) | discretisation uncertainty | alternative reading | TU/e experiment | thesis (Fluent) |",
    "|---|---|---|---|---|---|",
    f"| θ_max [deg] | {s['theta_max_deg']:.2f} | {u_theta} | {alt('theta_max_deg', '%.2f')} | {EXPERIMENT[1]} | {THESIS[1]} |",
    f"| time of θ_max, t' [s] | {s['t_theta_max']:.3f} | {u_time} | {alt('t_theta_max', '%.3f')} | {EXPERIMENT[0]} | {THESIS[0]} |",
    f"| θ_min [deg] | {s['theta_min_deg']:.2f} | | {alt('theta_min_deg', '%.2f')} | | |",
    f"| max abs(θ_cycle3 − θ_cycle2) [deg] | {s['cycle_difference_deg']:.3f} | | {alt('cycle_difference_deg', '%.3f')} | | |",
    f"| Δp(inlet − outlet) max [Pa] | {s['pressure_difference_max']:.1f} | | {alt('pressure_difference_max', '%.1f')} | | |",
    "",
    f"θ_max − experiment: {s['theta_max_deg'] - EXPERIMENT[1]:+.2f}°; θ_max − thesis: {s['theta_max_deg'] - THESIS[1]:+.2f}°; "
    f"t_max − experiment: {s['t_theta_max'] - EXPERIMENT[0]:+.3f} s; t_max − thesis: {s['t_theta_max'] - THESIS[0]:+.3f} s.",
    "",
    f"Run: {s['steps']} steps, {s['remeshes']} remeshes (lowest accepted mesh quality {s['min_mesh_quality']:.3f}), "
    f"{s['dofs']} unknowns on the last mesh, {s['newton_iterations']} Newton iterations "
    f"({s['newton_iterations'] / s['steps']:.2f} per step, at most {s['worst_newton_iterations']}), {s['factorizations']} "
    f"factorizations ({s['factorizations'] / s['steps']:.3f} per step), {s['step_cuts']} step cuts, "
    f"{s['stop_active_steps']} steps on a stop, {s['impacts']} impacts on a stop, {s['wall_seconds']:.0f} s wall.",
]
# Remeshes per cycle, from the run's remeshes.csv (step, time, ...).
if (primary / "remeshes.csv").exists():
    rt = [float(r["time [s]"]) for r in csv.DictReader(open(primary / "remeshes.csv"))]
    per = [sum(1 for x in rt if k * T + 1e-9 < x <= (k + 1) * T + 1e-9) for k in range(cycles)]
    lines += ["", "Remeshes per cycle: " + ", ".join(str(n) for n in per) + "."]
# Δp(inlet − outlet) over the third cycle: the thesis says it is zero at t' = 0.88 and 2.11 s
# and spans about ±60 Pa in its plots (the closing impact excepted).
t, dp = h["time_s"], h["pressure_difference_Pa"]
m = t >= t0 - 1e-9
tc, dc = t[m] - t0, dp[m]
crossings = [tc[k] - dc[k] * (tc[k + 1] - tc[k]) / (dc[k + 1] - dc[k]) for k in range(len(tc) - 1)
             if dc[k] != 0 and np.sign(dc[k]) != np.sign(dc[k + 1])]
closing = np.argmin(dc)
impact = tc[closing]
before = [c for c in crossings if c < impact - 1e-3]
after = [c for c in crossings if c >= impact - 1e-3]
settle = np.abs(dc[tc > impact + 0.005]).max() if np.any(tc > impact + 0.005) else 0.0
dt_closing = h["dt_s"][m][closing]
impact_step = (f"an inelastic impact: the flow next to it is stopped in an impulse step of {dt_closing:.0e} s, "
               "whose Δp is the impulse over that step" if dt_closing < 0.01 * np.median(h["dt_s"])
               else "an inelastic impact stops it within one step")
lines += ["", f"Δp(inlet − outlet), third cycle: zero at t' = " + ", ".join(f"{c:.3f}" for c in before) +
          " s (thesis: 0.88 and 2.11 s)" + (f", then {len(after)} times while it settles after the closing impact "
          f"(|Δp| ≤ {settle:.0f} Pa from 5 ms after it)" if after else "") + "; range " +
          f"{dc.min():.0f} to {dc.max():.0f} Pa, the minimum at t' = "
          f"{tc[closing]:.3f} s where the leaflet arrives on its closed stop ({impact_step}); without that step "
          f"the range is {np.delete(dc, [closing - 1, closing, closing + 1]).min():.0f} to "
          f"{dc.max():.0f} Pa (thesis plots: about ±60 Pa)."]
if n_theta:
    lines += ["", f"Uncertainty of θ_max: {n_theta}.", f"Uncertainty of its time: {n_time}.",
              "Combined, where both families are asymptotic, as the root sum of squares of the mesh and "
              "time-step parts."]

# The study: the acceptance criteria, and backward Euler beside BDF2.
if study_rows:
    lines += ["", f"## Convergence (`{study_dir}`)", ""]
    for fam, what in (("mesh", "meshes"), ("time_step_bdf2", "time steps (BDF2)"),
                      ("time_step_backward_euler", "time steps (backward Euler)")):
        for r in study_rows:
            if r["family"] == fam and r["output"] == "theta_max_deg":
                ch = float(r["change_finest"])
                lines.append(f"- θ_max between the two finest {what}: {float(r['f2']):.3f}° → {float(r['f1']):.3f}°, "
                             f"change {ch:.3f}° ({'below' if ch < 0.5 else 'NOT below'} 0.5°); observed order "
                             f"{float(r['order']):.2f}; {r.get('verdict') or r['behaviour']}.")
    levels = list(csv.DictReader(open(study_dir / "levels.csv")))
    by = {}
    for lv in levels:
        sm = json.load(open(study_dir / lv["run"] / "summary.json"))
        by[(lv["family"], float(lv["value"]))] = sm
    dts = sorted({float(l["value"]) for l in levels if l["family"].startswith("time_step")}, reverse=True)
    if dts:
        lines += ["", "### Backward Euler and BDF2 side by side (same mesh)", "",
                  "| Δt [ms] | θ_max BE [deg] | θ_max BDF2 [deg] | t' of θ_max BE [s] | t' of θ_max BDF2 [s] | cycle difference BE / BDF2 [deg] |",
                  "|---|---|---|---|---|---|"]
        for dt in dts:
            be, b2 = by.get(("time_step_backward_euler", dt)), by.get(("time_step_bdf2", dt))
            if not be or not b2:
                continue
            lines.append(f"| {1000 * dt:.4g} | {be['theta_max_deg']:.3f} | {b2['theta_max_deg']:.3f} | {be['t_theta_max']:.4f} | "
                         f"{b2['t_theta_max']:.4f} | {be['cycle_difference_deg']:.3f} / {b2['cycle_difference_deg']:.3f} |")
    if (study_dir / "curve_orders.csv").exists():
        lines += ["", "Observed order of the whole curve θ(t) per time window (max difference of successive levels on "
                  "the coarsest level's times):", "", "| family | window t [s] | coarse − mid [deg] | mid − fine [deg] | p |",
                  "|---|---|---|---|---|"]
        for r in csv.DictReader(open(study_dir / "curve_orders.csv")):
            lines.append(f"| {r['family']} | [{r['t0']}, {r['t1']}] | {float(r['difference_coarse_mid']):.3g} | "
                         f"{float(r['difference_mid_fine']):.3g} | {float(r['order']):.2f} |")
    lines += ["", "Full tables and plots: `" + str(study_dir / "study.md") + "`, `" + str(study_dir / "figures") + "/`."]
open(out / "report.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
print(f"\nreport: {out / 'report.md'}\nplot:   {out / 'angle.png'}")
if (primary / "figures" / "README.md").exists():
    print(f"figures of the run: {primary / 'figures'}/ (index: README.md)")
