#!/usr/bin/python3
"""Valves from geometry files (issue 21): runs the shipped valves both ways, from their generator
and from their geometry files, and the tilting-disc valve no generator knows, then writes the
comparison into validation/geometry/README.md between the lines
'<!-- compare.py: begin -->' and '<!-- compare.py: end -->', with two plots beside it.

    /usr/bin/python3 validation/geometry/compare.py [--report-only]

Runs (each skipped when its folder holds a completed run; two at a time):
  TU/e       cases/tue_validation.toml and cases/tue_validation_geometry.toml, three cycles
  bileaflet  cases/bileaflet_2d_straight.toml and cases/bileaflet_2d_straight_geometry.toml,
             the first cycle (time.end = 1 s)
  disc       cases/tilting_disc_2d.toml, three cycles
then the meshing benchmark (build/apps/valvefsi_bench_remesh) on both pairs.
--report-only writes the section from the output folders as they are (no benchmark).
Environment: VALVEFSI (default <repo>/build/apps/valvefsi).
"""
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

here = Path(__file__).resolve().parent
repo = here.parents[1]
exe = os.environ.get("VALVEFSI", str(repo / "build/apps/valvefsi"))
bench = str(Path(exe).parent / "valvefsi_bench_remesh")
out = here / "out"
BEGIN, END = "<!-- compare.py: begin -->", "<!-- compare.py: end -->"
RUNS = {  # folder: (case, overrides)
    "tue_generator": ("tue_validation.toml", []),
    "tue_files": ("tue_validation_geometry.toml", []),
    "ats_generator": ("bileaflet_2d_straight.toml", ["time.end=1.0"]),
    "ats_files": ("bileaflet_2d_straight_geometry.toml", ["time.end=1.0"]),
    "tilting_disc": ("tilting_disc_2d.toml", []),
}
# The upper ATS leaflet seats on the housing where its outer corner is contact.min_gap below it:
# y_p + e cos(phi) + (t/2) sin(phi) = R_o - min_gap (cases/urdf/ats22_bileaflet.urdf's numbers).
ATS_SEAT = dict(y_p=0.008389468, e=0.002, half_t=0.00035, R_o=0.0104, gap=5.5e-5)


def completed(d):
    s = d / "summary.json"
    return s.exists() and json.load(open(s)).get("status") == "completed"


def run_all():
    procs = []
    for name, (case, sets) in RUNS.items():
        d = out / name
        if completed(d):
            continue
        cmd = [exe, "run", str(repo / "cases" / case), "--out", str(d), "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        if (d / "checkpoint.bin").exists():
            cmd.append("--restart")
        procs.append(subprocess.Popen(cmd))
        if len(procs) == 2:
            procs.pop(0).wait()
    for p in procs:
        p.wait()


def history(d):
    with open(d / "history.csv") as f:
        r = csv.reader(f)
        head = next(r)
        rows = [[float(v) if v not in ("", "nan") else math.nan for v in x] for x in r]
    return head, np.array(rows)


def column(h, a, name):
    return a[:, h.index(name)]


def summary(d):
    return json.load(open(d / "summary.json"))


# The generator takes the pivot offset from the URDF box, whose centre is written rounded
# (3.532980 mm below the pivot): e = c/2 - 3.532980 mm = 2.0000005 mm; the shape file draws 2 mm.
E_GENERATOR = 0.011065961 / 2 - 0.003532980


def exact_seat_deg(e=ATS_SEAT["e"]):
    s = ATS_SEAT
    f = lambda p: s["y_p"] + e * math.cos(p) + s["half_t"] * math.sin(p) - (s["R_o"] - s["gap"])
    lo, hi = math.radians(20), math.radians(40)
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (lo, m) if f(lo) * f(m) <= 0 else (m, hi)
    return math.degrees(lo)


def cycles_of(d):
    s = summary(d)
    return s.get("cycles") or round(s["end_time"] / 1.0)


def tue_rows():
    rows = ["| TU/e, three cycles | generator | files |", "|---|---|---|"]
    g, f = summary(out / "tue_generator"), summary(out / "tue_files")
    for label, key, fmt in [("θ_max, third cycle [deg]", "theta_max_deg", "{:.3f}"),
                            ("its time t' [s]", "t_theta_max", "{:.4f}"),
                            ("cycle difference [deg]", "cycle_difference_deg", "{:.3f}"),
                            ("remeshes (per cycle)", "remeshes", "{}"),
                            ("worst quality met", "min_mesh_quality", "{:.3f}"),
                            ("cells at t = 0", "cells", "{}"),
                            ("wall [s]", "wall_seconds", "{:.0f}")]:
        cell = lambda s: fmt.format(s[key]) + (f" ({s[key] / 3:.0f})" if key == "remeshes" else "")
        rows.append(f"| {label} | {cell(g)} | {cell(f)} |")
    rows.append(f"| **difference** θ_max, t' | | {f['theta_max_deg'] - g['theta_max_deg']:+.3f}°, "
                f"{f['t_theta_max'] - g['t_theta_max']:+.4f} s |")
    return rows


def ats_rows():
    gd, fd = out / "ats_generator", out / "ats_files"
    hg, g = history(gd)
    hf, f = history(fd)
    t = column(hg, g, "time [s]")
    rows = ["| ATS bileaflet, first cycle | generator | files | difference |", "|---|---|---|---|"]
    for k, name in enumerate(["upper", "lower"]):
        q = f"q{k} [rad]"
        qf = np.interp(t, column(hf, f, "time [s]"), column(hf, f, q))
        d = np.degrees(np.abs(qf - column(hg, g, q)))
        j = int(np.nanargmax(d))
        rows.append(f"| {name} leaflet: max \\|Δθ(t)\\| over the cycle | | | {np.nanmax(d):.3f}° (at t = {t[j]:.4f} s); "
                    f"mean {np.nanmean(d):.4f}° |")
    # The seat: both leaflets held on the housing at the end of the closed phase (t = 0.95 s).
    seat, seat_gen = exact_seat_deg(), exact_seat_deg(E_GENERATOR)
    for k, name in enumerate(["upper", "lower"]):
        vals = []
        for h, a in ((hg, g), (hf, f)):
            tt, q = column(h, a, "time [s]"), column(h, a, f"q{k} [rad]")
            phi = math.degrees(np.interp(0.95, tt, q))
            vals.append(phi if k == 0 else 180 - phi)
        rows.append(f"| {name} seat φ at t = 0.95 s [deg] | {vals[0]:.10f} | {vals[1]:.10f} | {vals[1] - vals[0]:+.2e}° |")
        rows.append(f"| ... its exact geometric seat (pivot offset e = {1e3 * E_GENERATOR:.7f} / 2 mm) | {seat_gen:.10f} | "
                    f"{seat:.10f} | each run {vals[0] - seat_gen:+.1e}° / {vals[1] - seat:+.1e}° from its own |")
    sg, sf = summary(gd), summary(fd)
    for label, key in [("stroke volume [ml]", "stroke_volume_ml"), ("closing volume [ml]", "closing_volume_ml"),
                       ("leakage volume [ml]", "leakage_volume_ml"), ("regurgitation [%]", "regurgitation_percent"),
                       ("closure time [s]", "closure_time_s"), ("EOA (Gorlin) [cm²]", "eoa_gorlin_cm2"),
                       ("remeshes", "remeshes"), ("worst quality met", "min_mesh_quality"), ("cells at t = 0", "cells"),
                       ("wall [s]", "wall_seconds")]:
        a, b = sg.get(key), sf.get(key)
        if a is None or b is None:
            continue
        rel = f"{100 * (b / a - 1):+.2f} %" if a else ""
        fmt = "{:.0f}" if key in ("remeshes", "cells", "wall_seconds") else "{:.4g}"
        rows.append(f"| {label} | {fmt.format(a)} | {fmt.format(b)} | {rel} |")
    return rows


def disc_rows():
    d = out / "tilting_disc"
    s = summary(d)
    h, a = history(d)
    t, q = column(h, a, "time [s]"), np.degrees(column(h, a, "q0 [rad]"))
    rows = ["| tilting disc, per cycle | " + " | ".join(f"cycle {c + 1}" for c in range(int(math.ceil(t[-1] - 1e-9)))) + " |",
            "|---|" + "---|" * int(math.ceil(t[-1] - 1e-9))]
    lo, hi, t_open, t_close = [], [], [], []
    for c in range(int(math.ceil(t[-1] - 1e-9))):
        m = (t >= c) & (t <= c + 1)
        lo.append(q[m].min()), hi.append(q[m].max())
        opened = t[m][q[m] > 74.99]
        t_open.append(f"{opened[0] - c:.3f}–{opened[-1] - c:.3f}" if len(opened) else "never")
    rows.append("| φ range [deg] | " + " | ".join(f"{a:.3f}–{b:.3f}" for a, b in zip(lo, hi)) + " |")
    rows.append("| on the 75° stop, t − cycle start [s] | " + " | ".join(t_open) + " |")
    dp, inflow = column(h, a, "pressure_difference [Pa]") / 133.322, column(h, a, "inflow_velocity [m/s]")
    peaks = []
    for c in range(int(math.ceil(t[-1] - 1e-9))):
        m = (t >= c) & (t <= c + 1) & (inflow > 0)
        peaks.append(f"{dp[m].max():.2f}")
    rows.append("| peak Δp in forward flow [mmHg] | " + " | ".join(peaks) + " |")
    rows.append("")
    rows.append("| index (last cycle, `summary.json`) | value |")
    rows.append("|---|---|")
    for key in ["stroke_volume_ml", "closing_volume_ml", "leakage_volume_ml", "regurgitation_percent", "closure_time_s",
                "end_forward_flow_s", "dp_mean_forward_mmHg", "dp_max_mmHg", "eoa_gorlin_cm2", "eoa_continuity_cm2",
                "performance_index", "min_contact_gap_m", "impacts", "remeshes", "min_mesh_quality", "cells", "steps",
                "wall_seconds"]:
        if key in s:
            v = s[key]
            rows.append(f"| `{key}` | {v:.4g} |" if isinstance(v, float) else f"| `{key}` | {v} |")
    rows += ["", "`dp_max_mmHg` is the largest Δp of the cycle, which is the pressure spike of the disc's arrival on",
             "the seat (an incompressible fluid stopped by a rigid body in steps of about 1 µs): the forward-flow",
             "peak is the row above."]
    return rows


def plots():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.6))
    h, a = history(out / "tilting_disc")
    ax.plot(column(h, a, "time [s]"), np.degrees(column(h, a, "q0 [rad]")), lw=1.2)
    ax.axhline(75, color="k", ls=":", lw=0.8)
    ax.axhline(exact_disc_seat_deg(), color="k", ls="--", lw=0.8)
    ax.set_xlabel("t [s]"), ax.set_ylabel("disc angle φ from the valve plane [deg]")
    ax.set_title("tilting disc (cases/tilting_disc_2d.toml): opening stop 75°, seat ring")
    fig.tight_layout(), fig.savefig(here / "tilting_disc_angle.png", dpi=130)
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for name, style in (("ats_generator", "-"), ("ats_files", "--")):
        h, a = history(out / name)
        tt = column(h, a, "time [s]")
        ax.plot(tt, np.degrees(column(h, a, "q0 [rad]")), style, color="C0", lw=1.1, label=f"upper, {name[4:]}")
        ax.plot(tt, 180 - np.degrees(column(h, a, "q1 [rad]")), style, color="C1", lw=1.1, label=f"lower, {name[4:]}")
    ax.set_xlabel("t [s]"), ax.set_ylabel("φ [deg]"), ax.legend(fontsize=8)
    ax.set_title("ATS bileaflet, first cycle: generator (solid) and geometry files (dashed)")
    fig.tight_layout(), fig.savefig(here / "ats_first_cycle.png", dpi=130)


def exact_disc_seat_deg():
    # Both ends of the disc reach the ring's flat (R_o = 10 mm) less contact.min_gap at this angle:
    # the upper (minor) corner at y_p + e cos(phi) + (t/2) sin(phi) = R_o - min_gap.
    y_p, e, half_t, target = 0.003945270, 0.006009199, 0.0005, 0.010 - 5.5e-5
    f = lambda p: y_p + e * math.cos(p) + half_t * math.sin(p) - target
    lo, hi = math.radians(5), math.radians(30)
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (lo, m) if f(lo) * f(m) <= 0 else (m, hi)
    return math.degrees(lo)


def bench_rows():
    rows = []
    for pair in (("tue_validation.toml", "tue_validation_geometry.toml"),
                 ("bileaflet_2d_straight.toml", "bileaflet_2d_straight_geometry.toml")):
        r = subprocess.run([bench] + [str(repo / "cases" / c) for c in pair], capture_output=True, text=True)
        lines = r.stdout.strip().splitlines()
        rows += lines if not rows else lines[2:]
    return rows


def main():
    report_only = "--report-only" in sys.argv[1:]
    out.mkdir(parents=True, exist_ok=True)
    if not report_only:
        run_all()
    text = ["", "Generated by `/usr/bin/python3 validation/geometry/compare.py` (runs under validation/geometry/out/).", ""]
    text += tue_rows() + [""] + ats_rows() + [""]
    text += [f"Tilting disc (`cases/tilting_disc_2d.toml`), {cycles_of(out / 'tilting_disc')} cycles; the exact seat, "
             f"both ends `contact.min_gap` from the ring: φ = {exact_disc_seat_deg():.4f}°.", ""] + disc_rows() + [""]
    if not report_only:
        text += ["Meshing one pose, mean over 20 poses from the initial angles to the opening stops (`valvefsi_bench_remesh`, in this run):", ""]
        text += bench_rows() + [""]
    plots()
    text += ["![tilting disc angle](tilting_disc_angle.png)", "", "![ATS first cycle](ats_first_cycle.png)", ""]
    readme = here / "README.md"
    body = readme.read_text() if readme.exists() else ""
    block = BEGIN + "\n" + "\n".join(text) + "\n" + END
    if BEGIN in body:
        body = body[: body.index(BEGIN)] + block + body[body.index(END) + len(END):]
    else:
        body += "\n" + block + "\n"
    readme.write_text(body)
    print("\n".join(text))


if __name__ == "__main__":
    main()
