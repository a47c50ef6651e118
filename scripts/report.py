#!/usr/bin/python3
"""The standard figures of a run or study folder, in OUT/figures/ with an index (README.md):

  valve (a rigid leaflet, bileaflet or disc, or a [beam] leaflet):
    angle.png       each leaflet's angle θ(t) with its URDF stops (a beam leaflet: its tip)
    flow.png        the pressure difference Δp(t) between the two probes, and the flow Q(t)
    contact.png     the contact force between leaflets and walls, or the stops' moment
    wss.png         the wall shear stress on both leaflet faces (mean and maximum)
    cycles.png      each cardiac cycle's θ over the cycle's own time, overlaid
  cylinder:
    forces.png      c_D(t) and c_L(t) (one point for a steady run)
  study (valvefsi study):
    study_OUTPUT.png        each family's output against its h (or Δt), the Richardson
                            value and the finest level's GCI band
    study_curves_FAMILY.png the study's `curve` column for each level

    /usr/bin/python3 scripts/report.py OUT     (what `valvefsi report OUT` runs)

Only Debian's python3-matplotlib and python3-numpy; the case is read from OUT/case.toml, the
resolved case every run writes.
"""
import csv
import json
import math
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MMHG = 133.322  # Pa


class Figures:
    """OUT/figures/ and its index, one line per figure."""

    def __init__(self, out):
        self.dir = out / "figures"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.index = []

    def save(self, fig, name, what):
        fig.tight_layout()
        fig.savefig(self.dir / name, dpi=110)
        plt.close(fig)
        self.index.append((name, what))

    def write_index(self, title, notes):
        lines = [f"# {title}", "", "Written by `valvefsi report` (scripts/report.py).", ""]
        lines += [f"- `{n}`: {w}" for n, w in self.index] + [""]
        lines += [f"- {n}" for n in notes] + ([""] if notes else [])
        (self.dir / "README.md").write_text("\n".join(lines))


def history(out):
    """history.csv as {column name: array}, the names as the file writes them."""
    with open(out / "history.csv") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], np.array([[float(x) for x in r] for r in rows[1:] if r], dtype=float)
    if body.size == 0:
        sys.exit(f"report: {out / 'history.csv'}: no steps yet")
    return {name: body[:, k] for k, name in enumerate(head)}


def case_of(out):
    path = out / "case.toml"
    return tomllib.loads(path.read_text()) if path.exists() else {}


def period_of(case):
    for b in case.get("boundary", {}).values():
        if isinstance(b, dict) and "period" in b:
            return float(b["period"])
    return case.get("indices", {}).get("period")


def joint_limits(case):
    """{joint: (lower, upper)} in degrees from the case's URDF, for the joints it uses."""
    body = case.get("body", {})
    urdf = body.get("urdf")
    if not urdf or not Path(urdf).exists():
        return {}
    names = body.get("joints") or ([body["joint"]] if "joint" in body else [])
    limits = {}
    for j in ET.parse(urdf).getroot().iter("joint"):
        lim = j.find("limit")
        if j.get("name") in names and lim is not None:
            limits[j.get("name")] = (math.degrees(float(lim.get("lower"))), math.degrees(float(lim.get("upper"))))
    return limits


def leaflet_angles(h, case):
    """[(label, θ in degrees, (lower, upper) stops or None)] of the rigid leaflets."""
    limits = joint_limits(case)
    names = case.get("body", {}).get("joints") or [case.get("body", {}).get("joint", "leaflet")]
    if "theta [deg]" in h:
        return [(names[0], h["theta [deg]"], limits.get(names[0]))]
    found, k = [], 0
    while f"q{k} [deg]" in h:
        name = names[k] if k < len(names) else f"q{k}"
        found.append((name, h[f"q{k} [deg]"], limits.get(name)))
        k += 1
    return found


def angle_figure(figs, h, t, angles):
    fig, ax = plt.subplots(figsize=(9, 3.8))
    for k, (name, theta, stops) in enumerate(angles):
        ax.plot(t, theta, color=f"C{k}", lw=1.2, label=f"{name}")
        for s in stops or ():
            ax.axhline(s, color=f"C{k}", ls=":", lw=0.9)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("θ [deg]")
    ax.set_title("leaflet angles; dotted: the URDF stops", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figs.save(fig, "angle.png", "each leaflet's angle θ(t) [deg], its URDF stops dotted")


def tip_figure(figs, t, h):
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(t, 1e3 * h["tip_x [m]"], label="tip x")
    ax.plot(t, 1e3 * h["tip_y [m]"], label="tip y")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip position [mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figs.save(fig, "angle.png", "the beam leaflet's tip position x(t), y(t) [mm] (a flexible leaflet has no one angle)")


def robust_limits(values):
    """The y range of the bulk of a series (1st to 99th percentile, padded), and whether it clips:
    an impact on a stop or a seat is an impulse over one short step, its Δp far beyond the flow's."""
    lo, hi = np.percentile(values, [1, 99])
    pad = 0.25 * max(hi - lo, 1e-12)
    lo, hi = lo - pad, hi + pad
    return (lo, hi), bool(values.min() < lo or values.max() > hi)


def flow_figure(figs, h, t, case):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True)
    dp = h["pressure_difference [Pa]"]
    in_mmhg = np.percentile(np.abs(dp), 99) > 5 * MMHG  # a valve's mmHg, a model's Pa
    shown = dp / MMHG if in_mmhg else dp
    unit = "mmHg" if in_mmhg else "Pa"
    a1.plot(t, shown, lw=1)
    (lo, hi), clipped = robust_limits(shown)
    points = case.get("forces", {}).get("pressure_points")
    title = f"p at {points[0]} − p at {points[1]} [m]" if points and len(points) == 2 else "Δp"
    if clipped:
        a1.set_ylim(lo, hi)
        title += f"; clipped: impact steps reach {shown.min():.0f} to {shown.max():.0f} {unit}"
    a1.set_ylabel(f"Δp [{unit}]")
    a1.set_title(title, fontsize=9)
    depth = case.get("indices", {}).get("depth")
    if "flow_in [m2/s]" in h and depth:
        a2.plot(t, 1e6 * depth * h["flow_in [m2/s]"], lw=1)
        a2.set_ylabel(f"Q [ml/s] (depth {1e3 * depth:g} mm)")
        what = "Q(t) [ml/s] through the inlet"
    else:
        a2.plot(t, h["inflow_velocity [m/s]"], lw=1)
        a2.set_ylabel("inflow velocity [m/s]")
        what = "the inflow velocity (no [indices] depth for a flow rate)"
    a2.set_xlabel("t [s]")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.axhline(0, color="k", lw=0.5)
    figs.save(fig, "flow.png", f"Δp(t) [{unit}] between the two pressure probes (impact spikes clipped, their "
              f"range in the title), and {what}")


def contact_figure(figs, h, t):
    fig, ax = plt.subplots(figsize=(9, 3.4))
    if "contact_force [N/m]" in h:
        ax.plot(t, h["contact_force [N/m]"], lw=1)
        ax.set_ylabel("contact force [N/m]")
        what = "the contact force between the bodies and the walls [N per m of depth]"
    else:
        ax.plot(t, h["stop_moment [N m/m]"], lw=1)
        ax.set_ylabel("stop moment [N m/m]")
        what = "the opening stops' moment on the leaflet [N m per m of depth] (a hinged leaflet on stops has no contact)"
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    figs.save(fig, "contact.png", what)


def wss_figure(figs, h, t):
    fig, ax = plt.subplots(figsize=(9, 3.8))
    for k, face in enumerate(("ventricular", "aortic")):
        ax.plot(t, h[f"wss_{face}_max [Pa]"], color=f"C{k}", lw=1, label=f"{face} face, max")
        ax.plot(t, h[f"wss_{face}_avg [Pa]"], color=f"C{k}", lw=1, ls="--", label=f"{face} face, mean")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("wall shear stress [Pa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figs.save(fig, "wss.png", "the wall shear stress on the leaflet's ventricular and aortic faces, maximum and mean [Pa]")


def cycles_figure(figs, t, curves, period):
    """curves: [(label, values)], one line style each; the cycles are the colours."""
    cycles = int(math.floor(t[-1] / period + 1e-9))
    fig, ax = plt.subplots(figsize=(9, 3.8))
    for k, (label, value) in enumerate(curves):
        for c in range(cycles + 1):
            sel = (t >= c * period - 1e-12) & (t <= (c + 1) * period + 1e-12)
            if np.count_nonzero(sel) > 1:
                part = "" if c < cycles else " (part)"
                ax.plot(t[sel] - c * period, value[sel], color=f"C{c}", ls=("-", "--", ":")[k % 3], lw=1,
                        label=f"{label}, cycle {c + 1}{part}")
    ax.set_xlabel(f"t − (cycle − 1) T [s], T = {period:g} s")
    ax.set_ylabel(" / ".join(label for label, _ in curves))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=len(curves))
    names = " and ".join(label for label, _ in curves)
    figs.save(fig, "cycles.png", f"{names} over each cycle's own time, the cycles overlaid (how close to periodic)")


def valve_report(out, figs, h):
    case, t = case_of(out), h["time [s]"]
    angles = leaflet_angles(h, case)
    notes = []
    if angles:
        angle_figure(figs, h, t, angles)
    elif "tip_x [m]" in h:
        tip_figure(figs, t, h)
    if "pressure_difference [Pa]" in h:
        flow_figure(figs, h, t, case)
    if "contact_force [N/m]" in h or "stop_moment [N m/m]" in h:
        contact_figure(figs, h, t)
    if "wss_aortic_max [Pa]" in h:
        wss_figure(figs, h, t)
    else:
        notes.append("no wss.png: this run's history has no leaflet wall shear stress (the rigid-bodies runs "
                     "record it only for a single hinged leaflet or a beam leaflet)")
    period = period_of(case)
    if period and t[-1] > period:
        curves = [(f"θ {name} [deg]", theta) for name, theta, _ in angles] or [("tip y [mm]", 1e3 * h["tip_y [m]"])]
        cycles_figure(figs, t, curves, period)
    else:
        notes.append("no cycles.png: the run is shorter than one cycle")
    return notes


def cylinder_report(out, figs, h):
    t = h["time [s]"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True)
    style = "o" if len(t) == 1 else "-"
    a1.plot(t, h["drag_coefficient"], style, lw=1)
    a2.plot(t, h["lift_coefficient"], style, lw=1, color="C1")
    a1.set_ylabel("c_D")
    a2.set_ylabel("c_L")
    a2.set_xlabel("t [s]")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    figs.save(fig, "forces.png", "the drag and lift coefficients c_D(t), c_L(t) on the cylinder")
    return []


def study_value_figures(out, figs, rows):
    for key in sorted({r["output"] for r in rows}):
        sel = [r for r in rows if r["output"] == key]
        fig, axes = plt.subplots(1, len(sel), figsize=(4.2 * len(sel), 3.6), squeeze=False)
        for ax, r in zip(axes[0], sel):
            h = [float(r[f"h{k}"]) for k in (1, 2, 3)]
            f = [float(r[f"f{k}"]) for k in (1, 2, 3)]
            ax.plot(h, f, "o-", label="levels")
            ext, gci = float(r["extrapolated"]), float(r["gci_fine"])
            if np.isfinite(ext):
                ax.axhline(ext, color="k", ls="--", lw=0.8, label=f"Richardson {ext:.4g}")
            if np.isfinite(gci) and gci > 0:
                ax.fill_between([0, max(h) * 1.1], f[0] * (1 - gci), f[0] * (1 + gci), color="C1", alpha=0.2,
                                label=f"GCI fine {100 * gci:.2g} %")
            ax.set_xlim(0, max(h) * 1.1)
            ax.set_xlabel(f"{r['parameter']} (h)")
            ax.set_title(f"{r['family']}: p = {float(r['order']):.2f}, {r['verdict']}", fontsize=8)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0][0].set_ylabel(key)
        figs.save(fig, f"study_{key}.png", f"{key} against each family's h (or Δt), the Richardson value dashed and "
                  "the finest level's GCI band shaded, where the study finds them")


def column(d, col):
    """The history column `col` ("theta [deg]") of a genfromtxt array, which mangles names."""
    want = col.split(" ")[0]
    unit = col.split("[")[-1].rstrip("]") if "[" in col else ""
    names = [n for n in d.dtype.names if n.startswith(want) and n.endswith(unit.replace("/", ""))]
    return d[names[0]]


def study_curve_figures(out, figs, levels):
    """One figure per family: a panel per compared column, every level's curve, the observed
    whole-curve order of each window in the panel's title."""
    by_family = {}
    for c in csv.DictReader(open(out / "curve_orders.csv")):
        by_family.setdefault(c["family"], {}).setdefault(c["column"], []).append(c)
    for fam, columns in by_family.items():
        fig, axes = plt.subplots(len(columns), 1, figsize=(9, 3.4 * len(columns)), squeeze=False, sharex=True)
        for ax, (col, windows) in zip(axes[:, 0], columns.items()):
            for lv in sorted((lv for lv in levels if lv["family"] == fam), key=lambda lv: -float(lv["spacing"])):
                run = out / lv["run"] / "history.csv"
                if run.exists():
                    d = np.genfromtxt(run, delimiter=",", names=True)
                    ax.plot(d["time_s"], column(d, col), lw=1, label=f"{lv['parameter']} = {lv['value']}")
            orders = ", ".join(f"p = {float(w['order']):.2f} on [{float(w['t0']):.3g}, {float(w['t1']):.3g}] s"
                               for w in windows)
            ax.set_ylabel(col)
            ax.set_title(f"{fam}: whole-curve order {orders}", fontsize=8)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[-1, 0].set_xlabel("time [s]")
        figs.save(fig, f"study_curves_{fam}.png", f"{', '.join(columns)} of every level of {fam} over time, with "
                  "the whole curve's observed order per window")


def study_report(out, figs):
    rows = list(csv.DictReader(open(out / "study.csv")))
    levels = list(csv.DictReader(open(out / "levels.csv")))
    study_value_figures(out, figs, rows)
    if (out / "curve_orders.csv").exists():
        study_curve_figures(out, figs, levels)
    return []


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report.py OUT (a run folder with history.csv, or a study folder with study.csv)")
    out = Path(sys.argv[1])
    figs = Figures(out)
    if (out / "study.csv").exists():
        kind, notes = "study", study_report(out, figs)
    elif (out / "history.csv").exists():
        h = history(out)
        if "drag_coefficient" in h:
            kind, notes = "cylinder", cylinder_report(out, figs, h)
        else:
            kind, notes = "valve", valve_report(out, figs, h)
    else:
        sys.exit(f"report: {out}: neither history.csv (a run) nor study.csv (a study)")
    summary = out / "summary.json"
    if kind == "study":
        status = f"{len(list(csv.DictReader(open(out / 'levels.csv'))))} levels"
    else:
        status = json.loads(summary.read_text()).get("status", "?") if summary.exists() else "no summary.json yet"
    figs.write_index(f"Figures of {out.name} ({kind}, {status})", notes)
    print(f"report: {len(figs.index)} figures of the {kind} run in {figs.dir}/ (index: {figs.dir / 'README.md'})")


if __name__ == "__main__":
    main()
