#!/usr/bin/python3
"""The headline comparison of issue 4: one full cycle (2.45 s, 1000 steps) of the chapter VII
valve (aortic_rigid_ch7_blood.toml: blood, I = 1.9545e-6, Δt = 2.45 ms) solved

  - monolithically with backward Euler (ValveFSI's case as shipped),
  - monolithically with BDF2,
  - partitioned with the thesis's dM/dθ̈ subiterations (eq. VII.40–41, δ = 0.1 rad/s², a
    3-decade drop of |M − Iθ̈|, backward Euler: the thesis's method),
  - partitioned with relaxed subiterations at a fixed ω = 0.01 (below the critical ω of the
    closed valve), to show the thesis's point that no fixed ω serves a whole cycle,
  - monolithically with adaptive BDF2 steps (time.adaptive, tolerances 1e-3 and 3e-4),
  - and a reference: monolithic BDF2 at Δt/4 = 0.6125 ms (4000 steps),
  the last three with the arrivals on and departures from the stops located in time
  (time.locate_impacts, as in the TU/e case),


two at a time on this machine (one core each), with the same fluid solver, mesh and Newton settings.
Per run: θ_max, fluid solves (one per step monolithic), Newton iterations, factorizations
and wall time, and their ratios to monolithic backward Euler; the accuracy of each as the largest
|θ(t) − θ_ref(t)| over the cycle (the reference interpolated linearly at the run's times), so
that the partitioned scheme and the monolithic solver are compared at equal accuracy too. From the dM/dθ̈ run's
coupling.csv: the step where the coupling is stiffest (largest −(dM/dθ̈)/I, smallest critical
ω = 2/(1 − (dM/dθ̈)/I)).

    /usr/bin/python3 validation/coupling/headline.py [OUT] [--reuse] [--skip TAG] [--set KEY=VALUE ...]

--reuse reports on the runs already in OUT instead of running them again; --skip TAG leaves a
run out (tags: mono_be, mono_bdf2, part_derivative, part_relaxed, mono_adaptive_1e-3,
mono_adaptive_3e-4, ref_bdf2_quarter; the first, the dM/dθ̈ run and the reference are needed).

Writes OUT/headline.md and OUT/headline.csv (default OUT: validation/coupling/out). About 20 min.
"""
import bisect
import csv
import math
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CH7_BLOOD, parse_args, rows, run, summary  # noqa: E402

import common  # noqa: E402

reuse = common.REUSE
SKIP = set()  # --skip TAG (e.g. part_relaxed, the slowest run): left out of this report
while "--skip" in sys.argv:
    i = sys.argv.index("--skip")
    SKIP.add(sys.argv[i + 1] if i + 1 < len(sys.argv) else "")
    del sys.argv[i:i + 2]
out, extra = parse_args("headline.py [OUT] [--reuse] [--skip TAG] [--set KEY=VALUE ...]")
I = 1.9545e-6
CYCLE = ["time.end=2.45", "output.fields_every=0", "output.checkpoint_every=1000000"]
# Adaptive steps and the reference locate each arrival on a stop and each departure from it
# (time.locate_impacts, as the TU/e case): without it an adaptive step straddles the
# departure from the open stop and θ leaves it up to 2° off in the open phase (measured).
LOCATED = ['time.scheme="bdf2"', "time.locate_impacts=true"]
ADAPTIVE = LOCATED + ["time.adaptive=true"]
RUNS = [
    ("monolithic, backward Euler", "mono_be", []),
    ("monolithic, BDF2", "mono_bdf2", ['time.scheme="bdf2"']),
    ("partitioned dM/dθ̈ (δ = 0.1), backward Euler", "part_derivative", ['coupling.mode="derivative"']),
    ("partitioned relaxed ω = 0.01, backward Euler", "part_relaxed", ['coupling.mode="relaxed"', "coupling.omega=0.01",
                                                                     "coupling.max_subiterations=60", "time.max_step_cuts=0"]),
    ("monolithic, adaptive BDF2, tol 1e-3", "mono_adaptive_1e-3", ADAPTIVE + ["time.tolerance=1e-3"]),
    ("monolithic, adaptive BDF2, tol 3e-4", "mono_adaptive_3e-4", ADAPTIVE + ["time.tolerance=3e-4"]),
    ("reference: monolithic BDF2, Δt = 0.6125 ms", "ref_bdf2_quarter", LOCATED + ["time.dt=0.0006125"]),
]

RUNS = [r for r in RUNS if r[1] not in SKIP]
# Two at a time, one core each (--threads 1), each compared pair side by side: this machine's
# speed drifts by tens of percent within minutes, so walls of runs made one after the other do
# not compare (the dM/dθ̈ run took 66–116 s in three such runs), while two runs made at once
# see the same machine (two such rounds: 89.2 / 87.6 s).
PAIRS = [("part_derivative", "mono_adaptive_1e-3"), ("mono_be", "mono_bdf2"),
         ("part_relaxed", "mono_adaptive_3e-4"), ("ref_bdf2_quarter",)]


def one_run(label, tag, sets):
    o = out / f"headline_{tag}"
    if reuse and (o / "summary.json").exists():  # --reuse: report on the runs already there
        s = summary(o)
        code, err = (0 if s.get("status") == "completed" else 1), s.get("error", "")
    else:
        print(f"headline: {label} ...", flush=True)
        code, err = run(CH7_BLOOD, o, CYCLE + sets + extra, check=False, flags=["--threads", "1"])
        s = summary(o)
    h = rows(o / "history.csv")
    return dict(label=label, tag=tag, ok=code == 0, error=err, s=s, steps=len(h),
                t_end=float(h[-1]["time [s]"]) if h else 0.0,
                theta=[float(r["theta [deg]"]) for r in h], time=[float(r["time [s]"]) for r in h],
                theta_max=max(float(r["theta [deg]"]) for r in h) if h else float("nan"))


by_tag = {tag: (label, tag, sets) for label, tag, sets in RUNS}
done = {}
with ThreadPoolExecutor(max_workers=2) as pool:
    for pair in PAIRS:
        futures = {t: pool.submit(one_run, *by_tag[t]) for t in pair if t in by_tag}
        done.update({t: f.result() for t, f in futures.items()})
results = [done[tag] for _, tag, _ in RUNS]

ref = results[0]
# θ_max sits on the opening stop (92.82°) for every scheme, so accuracy is also measured as the
# largest angle difference to monolithic backward Euler over the steps both reached (same Δt,
# same times), and the time of arrival on the stop.
UPPER = max(ref["theta"])


def arrival(r):
    return next((t for t, th in zip(r["time"], r["theta"]) if th >= UPPER - 1e-6), float("nan"))


def interpolate(ts, ys, t):
    """ys(t) on the piecewise-linear curve through (ts, ys); ts ascending."""
    i = bisect.bisect_left(ts, t)
    if i <= 0:
        return ys[0]
    if i >= len(ts):
        return ys[-1]
    w = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
    return (1 - w) * ys[i - 1] + w * ys[i]


def max_difference(r, base):
    """max over r's times (those base reached too) of |θ_r(t) − θ_base(t)|."""
    d = [abs(th - interpolate(base["time"], base["theta"], t))
         for t, th in zip(r["time"], r["theta"]) if base["time"] and t <= base["time"][-1] + 1e-12]
    return max(d) if d else float("nan")


fine = results[-1]
for r in results:
    r["max_dtheta"] = max_difference(r, ref)
    r["max_dtheta_ref"] = max_difference(r, fine) if r is not fine else 0.0
lines = ["# One cycle of aortic_rigid_ch7_blood, monolithic against partitioned", "",
         "Same mesh, fluid solver and Newton settings (modified Newton, tolerance 1e-10); run two at a time, one core "
         "each, in the pairs (dM/dθ̈, adaptive 1e-3), (BE, BDF2), (relaxed, adaptive 3e-4), then the reference.", "",
         "| coupling | θ_max [deg] | max \\|θ − θ_BE\\| [deg] | max \\|θ − θ_ref\\| [deg] | on the stop at [s] | steps "
         "| fluid solves / step | Newton its / step | factorizations | wall [s] | wall / monolithic BE |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
table = []
for r in results:
    s = r["s"]
    steps = max(r["steps"], 1)
    wall = s.get("wall_seconds", float("nan"))
    status = "" if r["ok"] else f" (failed at t = {r['t_end']:.4f} s)"
    row = dict(coupling=r["label"] + status, theta_max_deg=r["theta_max"], max_dtheta_deg=r["max_dtheta"],
               max_dtheta_ref_deg=r["max_dtheta_ref"],
               t_on_stop=arrival(r),
               steps=r["steps"], fluid_solves_per_step=s.get("fluid_solves", float("nan")) / steps,
               newton_per_step=s.get("newton_iterations", float("nan")) / steps,
               factorizations=s.get("factorizations", float("nan")), wall_seconds=wall,
               wall_ratio=wall / ref["s"].get("wall_seconds", float("nan")))
    table.append(row)
    lines.append(f"| {row['coupling']} | {row['theta_max_deg']:.3f} | {row['max_dtheta_deg']:.3f} | "
                 f"{row['max_dtheta_ref_deg']:.3f} | "
                 f"{row['t_on_stop']:.4f} | {row['steps']} | "
                 f"{row['fluid_solves_per_step']:.2f} | {row['newton_per_step']:.2f} | {row['factorizations']:.0f} | "
                 f"{wall:.1f} | {row['wall_ratio']:.2f} |")
for r in results:
    if not r["ok"]:
        lines += ["", f"{r['label']}: {r['error']}"]

# At equal accuracy: the cheapest monolithic run at least as accurate (against the reference) as
# the thesis's partitioned scheme.
part = next(r for r in results if r["tag"] == "part_derivative")
mono = [r for r in results if r["tag"].startswith("mono") and r["ok"] and r["max_dtheta_ref"] <= part["max_dtheta_ref"]]
if part["ok"] and mono:
    best = min(mono, key=lambda r: r["s"]["wall_seconds"])
    lines += ["", f"At equal accuracy: the partitioned dM/dθ̈ scheme (max |θ − θ_ref| = {part['max_dtheta_ref']:.3f}°) "
              f"against the cheapest monolithic run at least as accurate, {best['label']} ({best['max_dtheta_ref']:.3f}°): "
              f"wall {part['s']['wall_seconds']:.1f} / {best['s']['wall_seconds']:.1f} s = "
              f"**{part['s']['wall_seconds'] / best['s']['wall_seconds']:.2f}×**, factorizations "
              f"{part['s']['factorizations']} / {best['s']['factorizations']} = "
              f"{part['s']['factorizations'] / max(1, best['s']['factorizations']):.2f}×, fluid solves "
              f"{part['s']['fluid_solves']} / {best['s']['fluid_solves']} = "
              f"{part['s']['fluid_solves'] / max(1, best['s']['fluid_solves']):.2f}×."]

coupling = rows(out / "headline_part_derivative" / "coupling.csv")
ratios = {}
for c in coupling:
    D = float(c["dM_dthetaddot [kg m2/m]"])
    if c["converged"] == "1" and c["subiteration"] == "0" and D == D:  # NaN: resting on a stop, not measured
        ratios[float(c["time [s]"])] = -D / I
t_worst = max(ratios, key=ratios.get)
t_easy = min(ratios, key=ratios.get)
per_step = {}
for c in coupling:
    if c["converged"] == "1":
        per_step[c["step"]] = per_step.get(c["step"], 0) + 1
lines += ["", "From the dM/dθ̈ run (coupling.csv):", "",
          f"- stiffest coupling at t = {t_worst:.5f} s: −(dM/dθ̈)/I = {ratios[t_worst]:.1f}, critical ω = "
          f"{2 / (1 + ratios[t_worst]):.4f};",
          f"- softest at t = {t_easy:.5f} s: −(dM/dθ̈)/I = {ratios[t_easy]:.1f}, critical ω = {2 / (1 + ratios[t_easy]):.3f}"
          f" (a fixed ω below the first converges everywhere, but the error then falls by |1 − ω(1 + K)| = "
          f"{abs(1 - 0.01 * (1 + ratios[t_easy])):.3f} per subiteration at ω = 0.01 there: "
          f"{math.log(1e-3) / math.log(abs(1 - 0.01 * (1 + ratios[t_easy]))):.0f} subiterations per 3 decades);",
          f"- fluid solves per step: mean {sum(per_step.values()) / len(per_step):.2f}, max {max(per_step.values())}."]
with open(out / "headline.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
    w.writeheader()
    w.writerows(table)
(out / "headline.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
