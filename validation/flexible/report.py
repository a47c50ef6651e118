#!/usr/bin/python3
"""The flexible leaflet of the thesis's chapter XI (cases/flexible_leaflet_ch11.toml): leaflet
shapes in opening (t = 0, 0.03, 0.06, 0.09, 0.12 s) and closing (0.28 … 0.40 s) for N = 10 and
15 segments, two meshes and Δt = 1 and 0.5 ms (the thesis's Figures XI.7–XI.8), and the
face-averaged wall shear stress over the first cycle for the normal leaflet, a 4× stiffer one
(EI = 1.08e-4, k_s,hinge = 0.03) and a tenth of the flow (Figure XI.9).

Runs (2 at a time; each is the shipped case with --set overrides):
  base     N = 10, shipped mesh, Δt = 1 ms, 0 ≤ t ≤ 1 s   (shapes and shear)
  n15      N = 15                                0 ≤ t ≤ 0.45 s
  fine     N = 10, every element size × 0.7      0 ≤ t ≤ 0.45 s
  n15fine  N = 15, every element size × 0.7      0 ≤ t ≤ 0.45 s
  dt05     N = 10, Δt = 0.5 ms                   0 ≤ t ≤ 0.45 s
  dt025    N = 10, Δt = 0.25 ms                  0 ≤ t ≤ 0.45 s
  stiff    4 EI, k_s,hinge = 0.03                0 ≤ t ≤ 1 s
  q10      peak inflow 0.1 m/s (Q/10)            0 ≤ t ≤ 1 s
  perturb  peak inflow × (1 + 1e-6)              0 ≤ t ≤ 0.45 s  (sensitivity floor)
  requal   remesh_quality 0.28 instead of 0.3    0 ≤ t ≤ 0.45 s  (sensitivity floor)

The last two change no discretisation parameter (perturb) or only when the mesh is
regenerated (requal): their distance from base is the floor below which the other
differences cannot be read as discretisation error.

    /usr/bin/python3 validation/flexible/report.py [OUT] [--reuse]

Writes OUT/report.md, shapes.png, wss.png, wss.csv (default OUT: validation/flexible/out).
About 50 min on 2 cores.
"""
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

here = Path(__file__).resolve().parent
repo = here.parent.parent
exe = os.environ.get("VALVEFSI", str(repo / "build/apps/valvefsi"))
CASE = repo / "cases/flexible_leaflet_ch11.toml"
args = sys.argv[1:]
reuse = "--reuse" in args
args = [a for a in args if a != "--reuse"]
out = Path(args[0]) if args else here / "out"
out.mkdir(parents=True, exist_ok=True)

SHAPES = ["base", "n15", "fine", "dt05", "n15fine"]
RUNS = {
    "base": ["time.end=1.0"],
    "n15": ["time.end=0.45", "beam.segments=15"],
    "fine": ["time.end=0.45", "mesh.size_scale=0.7"],
    "dt05": ["time.end=0.45", "time.dt=0.0005", "output.fields_every=20"],
    "dt025": ["time.end=0.45", "time.dt=0.00025", "output.fields_every=40"],
    "n15fine": ["time.end=0.45", "beam.segments=15", "mesh.size_scale=0.7"],
    "stiff": ["time.end=1.0", "beam.bending_stiffness=1.08e-4", "beam.hinge_stiffness=0.03"],
    "q10": ["time.end=1.0", "boundary.inlet.peak_velocity=0.1"],
    "perturb": ["time.end=0.45", "boundary.inlet.peak_velocity=1.000001"],
    "requal": ["time.end=0.45", "mesh_motion.remesh_quality=0.28"],
}
LABEL = {"base": "N = 10, Δt = 1 ms", "n15": "N = 15", "fine": "finer mesh (×0.7)", "dt05": "Δt = 0.5 ms",
         "stiff": "4 EI, k_hinge = 0.03", "q10": "Q / 10", "dt025": "Δt = 0.25 ms",
         "n15fine": "N = 15, finer mesh", "perturb": "inflow × (1 + 1e-6)",
         "requal": "remesh quality 0.28"}
OPENING = [0.0, 0.03, 0.06, 0.09, 0.12]
CLOSING = [0.28, 0.31, 0.34, 0.37, 0.40]


def done(tag):
    f = out / tag / "summary.json"
    return f.exists() and json.loads(f.read_text()).get("status") == "completed"


todo = [t for t in RUNS if not (reuse and done(t))]
running = []
for tag in todo + [None, None]:
    while len(running) >= 2 or (tag is None and running):
        running[0][1].wait()
        t0, p0 = running.pop(0)
        print(f"report: {t0} finished ({p0.returncode})", flush=True)
        if tag is None:
            break
    if tag is None:
        continue
    cmd = [exe, "run", str(CASE), "--out", str(out / tag), "-q"]
    for s in RUNS[tag]:
        cmd += ["--set", s]
    print(f"report: {tag} ...", flush=True)
    running.append((tag, subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=open(out / f"{tag}.err", "w"))))


def table(path):
    with open(path) as f:
        r = list(csv.DictReader(f))
    return {k: np.array([float(x[k]) for x in r]) for k in r[0]}


runs = {t: (table(out / t / "history.csv"), table(out / t / "shape.csv"), json.loads((out / t / "summary.json").read_text()))
        for t in RUNS if (out / t / "summary.json").exists()}
failed = [t for t in RUNS if t in runs and runs[t][2].get("status") != "completed"]


def shape_at(shape, t):
    k = int(np.argmin(np.abs(shape["time [s]"] - t)))
    n = (len(shape) - 2) // 2
    return np.array([shape[f"x{i} [m]"][k] for i in range(n)]), np.array([shape[f"y{i} [m]"][k] for i in range(n)])


def tip(h, t):
    return np.interp(t, h["time [s]"], h["tip_x [m]"]), np.interp(t, h["time [s]"], h["tip_y [m]"])


# Shapes.
fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
styles = {"base": ("k", "-"), "n15": ("tab:blue", "--"), "fine": ("tab:red", ":"), "dt05": ("tab:green", "-."),
          "n15fine": ("tab:purple", (0, (5, 1)))}
for ax, times, title in ((axes[0], OPENING, "opening"), (axes[1], CLOSING, "closing")):
    th = np.linspace(0, np.pi, 100)
    ax.plot(60 + 20 * np.cos(th), 20 + 20 * np.sin(th), color="0.6", lw=1)  # the sinus (mm)
    ax.plot([0, 160], [20, 20], color="0.6", lw=1), ax.plot([0, 160], [0, 0], color="0.6", lw=1)
    for tag in SHAPES:
        if tag not in runs:
            continue
        c, ls = styles[tag]
        for k, t in enumerate(times):
            x, y = shape_at(runs[tag][1], t)
            ax.plot(1e3 * x, 1e3 * y, color=c, ls=ls, lw=1.2, label=LABEL[tag] if k == 0 else None)
            if tag == "base":
                ax.annotate(f"{t:.2f}", (1e3 * x[-1], 1e3 * y[-1]), fontsize=7)
    ax.set_xlim(30, 75), ax.set_ylim(0, 42), ax.set_aspect("equal"), ax.set_xlabel("x [mm]")
    ax.set_title(f"{title}: t = " + ", ".join(f"{t:.2f}" for t in times) + " s")
axes[0].set_ylabel("y [mm]"), axes[0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(out / "shapes.png", dpi=130)

# Wall shear stress.
fig, ax = plt.subplots(1, 2, figsize=(12, 4), sharex=True)
rows = []
for tag in ("base", "stiff", "q10"):
    if tag not in runs:
        continue
    h = runs[tag][0]
    ax[0].plot(h["time [s]"], h["wss_ventricular_avg [Pa]"], label=LABEL[tag])
    ax[1].plot(h["time [s]"], h["wss_aortic_avg [Pa]"], label=LABEL[tag])
    for k in range(len(h["time [s]"])):
        rows.append([tag, h["time [s]"][k], h["wss_ventricular_avg [Pa]"][k], h["wss_aortic_avg [Pa]"][k]])
for a, side in zip(ax, ("ventricular", "aortic")):
    a.set_title(f"face-averaged wall shear stress, {side} side"), a.set_xlabel("t [s]"), a.set_ylabel("[Pa]"), a.legend()
fig.tight_layout()
fig.savefig(out / "wss.png", dpi=130)
with open(out / "wss.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "time [s]", "wss_ventricular_avg [Pa]", "wss_aortic_avg [Pa]"])
    w.writerows(rows)

# Numbers.
L = ["# Flexible leaflet, chapter XI (flexible_leaflet_ch11)", ""]
if failed:
    L += ["Failed runs: " + ", ".join(f"{t} ({runs[t][2].get('error', '')})" for t in failed), ""]
L += ["| run | steps | dofs | Newton its/step (typical, worst) | remeshes | wall [s] | tip x max [mm] | tip y min [mm] |",
      "|---|---|---|---|---|---|---|---|"]
for tag, (h, _, s) in runs.items():
    its = h["newton_iterations"]
    L.append(f"| {LABEL[tag]} | {s.get('steps')} | {s.get('dofs')} | {np.median(its):.0f}, {its.max():.0f} | "
             f"{s.get('remeshes')} | {s.get('wall_seconds', float('nan')):.0f} | {1e3 * s.get('tip_x_max', float('nan')):.2f} | "
             f"{1e3 * s.get('tip_y_min', float('nan')):.2f} |")


def tip_difference(a, b, t_start=0.0, t_end=0.45):
    ha, hb = runs[a][0], runs[b][0]
    t = ha["time [s]"][(ha["time [s]"] >= t_start - 1e-9) & (ha["time [s]"] <= t_end + 1e-9)]
    xa, ya = tip(ha, t)
    xb, yb = tip(hb, t)
    d = np.hypot(xa - xb, ya - yb)
    return 1e3 * d.max(), t[int(np.argmax(d))]


L += ["", "Tip position differences, max [mm] (and when), over the opening (0–0.12 s), the open phase "
      "(0.12–0.25 s) and the closing (0.25–0.45 s):", "", "| against | opening | open | closing |", "|---|---|---|---|"]
for ref, other, what in (("base", "fine", "finer mesh (grid independence)"), ("base", "dt05", "Δt = 0.5 ms (time step)"),
                         ("dt05", "dt025", "Δt 0.5 → 0.25 ms (against dt05)"), ("base", "n15", "N = 15 (segments)"),
                         ("n15", "n15fine", "N = 15, finer mesh (against n15)"),
                         ("base", "perturb", "inflow × (1 + 1e-6) (sensitivity floor)"),
                         ("base", "requal", "remesh quality 0.28 (sensitivity floor)")):
    if ref in runs and other in runs:
        cells = [tip_difference(ref, other, a, b) for a, b in ((0, 0.12), (0.12, 0.25), (0.25, 0.45))]
        L.append(f"| {what} | " + " | ".join(f"{d:.3f} at {t:.3f} s" for d, t in cells) + " |")
# The closing as a whole, which the sensitivity floor leaves readable: when the tip first
# comes back within 2 mm of its rest x, and the mean tip x over 0.35–0.45 s.
L += ["", "Closing, per run: first time after 0.25 s with the tip within 2 mm of its rest x, and the tip x "
      "mean / range over 0.35–0.45 s [mm]:", "", "| run | back within 2 mm at | x mean | x range |", "|---|---|---|---|"]
for tag, (h, _, s) in runs.items():
    t, x = h["time [s]"], h["tip_x [m]"]
    near = (t > 0.25) & (x < x[0] + 0.002)
    when = f"{t[near][0]:.3f} s" if near.any() else "not by " + f"{t[-1]:.2f} s"
    w = (t > 0.35) & (t <= 0.45)
    L.append(f"| {LABEL[tag]} | {when} | {1e3 * x[w].mean():.2f} | {1e3 * x[w].min():.2f}–{1e3 * x[w].max():.2f} |")
if "base" in runs:
    h = runs["base"][0]
    x09 = tip(h, 0.09)[0]
    xmax_open = max(tip(h, t)[0] for t in np.arange(0.0, 0.25, 0.001))
    t_peak = h["time [s]"][int(np.argmax(np.where(h["time [s]"] < 0.25, h["tip_x [m]"], -1)))]
    x0, y0 = tip(h, 0.0)
    x1, y1 = tip(h, min(1.0, h["time [s]"][-1]))
    ty = h["tip_y [m]"][h["time [s]"] < 0.25]
    k_top = int(np.argmax(ty))
    L += ["", f"- Opening: the tip reaches x = {1e3 * xmax_open:.2f} mm at t = {t_peak:.3f} s "
              f"(x at 0.09 s: {1e3 * x09:.2f} mm). Its highest point towards the sinus, y = {1e3 * ty[k_top]:.2f} mm, "
              f"is at t = {h['time [s]'][k_top]:.3f} s; it settles back to y = {1e3 * tip(h, 0.15)[1]:.2f} mm by "
              f"0.15 s (the overshoot).",
          f"- End of the cycle: tip at ({1e3 * x1:.2f}, {1e3 * y1:.2f}) mm against ({1e3 * x0:.2f}, {1e3 * y0:.2f}) "
          f"at rest: {1e3 * np.hypot(x1 - x0, y1 - y0):.2f} mm from the closed position."]
L += ["", "Face-averaged wall shear stress, largest value over the first cycle [Pa]:", "",
      "| run | ventricular | aortic |", "|---|---|---|"]
for tag in ("base", "stiff", "q10"):
    if tag in runs:
        s = runs[tag][2]
        L.append(f"| {LABEL[tag]} | {s.get('wss_ventricular_avg_max', float('nan')):.3f} | {s.get('wss_aortic_avg_max', float('nan')):.3f} |")
(out / "report.md").write_text("\n".join(L) + "\n")
print("\n".join(L))
