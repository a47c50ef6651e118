#!/usr/bin/python3
"""The headline comparison of issue 4: one full cycle (2.45 s, 1000 steps) of the chapter VII
valve (aortic_rigid_ch7_blood.toml: blood, I = 1.9545e-6, Δt = 2.45 ms) solved

  - monolithically with backward Euler (ValveFSI's case as shipped),
  - monolithically with BDF2,
  - partitioned with the thesis's dM/dθ̈ subiterations (eq. VII.40–41, δ = 0.1 rad/s², a
    3-decade drop of |M − Iθ̈|, backward Euler: the thesis's method),
  - partitioned with relaxed subiterations at a fixed ω = 0.01 (below the critical ω of the
    closed valve), to show the thesis's point that no fixed ω serves a whole cycle,

one after the other on this machine, with the same fluid solver, mesh and Newton settings.
Per run: θ_max, fluid solves (one per step monolithic), Newton iterations, factorizations
and wall time, and their ratios to monolithic backward Euler. From the dM/dθ̈ run's
coupling.csv: the step where the coupling is stiffest (largest −(dM/dθ̈)/I, smallest critical
ω = 2/(1 − (dM/dθ̈)/I)).

    /usr/bin/python3 validation/coupling/headline.py [OUT] [--reuse] [--set KEY=VALUE ...]

--reuse reports on the runs already in OUT instead of running them again.

Writes OUT/headline.md and OUT/headline.csv (default OUT: validation/coupling/out). About 15 min.
"""
import csv
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CH7_BLOOD, parse_args, rows, run, summary  # noqa: E402

import common  # noqa: E402

reuse = common.REUSE
out, extra = parse_args("headline.py [OUT] [--reuse] [--set KEY=VALUE ...]")
I = 1.9545e-6
CYCLE = ["time.end=2.45", "output.fields_every=0", "output.checkpoint_every=1000000"]
RUNS = [
    ("monolithic, backward Euler", "mono_be", []),
    ("monolithic, BDF2", "mono_bdf2", ['time.scheme="bdf2"']),
    ("partitioned dM/dθ̈ (δ = 0.1), backward Euler", "part_derivative", ['coupling.mode="derivative"']),
    ("partitioned relaxed ω = 0.01, backward Euler", "part_relaxed", ['coupling.mode="relaxed"', "coupling.omega=0.01",
                                                                     "coupling.max_subiterations=60", "time.max_step_cuts=0"]),
]

results = []
for label, tag, sets in RUNS:
    o = out / f"headline_{tag}"
    if reuse and (o / "summary.json").exists():  # --reuse: report on the runs already there
        s = summary(o)
        code, err = (0 if s.get("status") == "completed" else 1), s.get("error", "")
    else:
        print(f"headline: {label} ...", flush=True)
        code, err = run(CH7_BLOOD, o, CYCLE + sets + extra, check=False)
        s = summary(o)
    h = rows(o / "history.csv")
    results.append(dict(label=label, tag=tag, ok=code == 0, error=err, s=s, steps=len(h),
                        t_end=float(h[-1]["time [s]"]) if h else 0.0,
                        theta=[float(r["theta [deg]"]) for r in h], time=[float(r["time [s]"]) for r in h],
                        theta_max=max(float(r["theta [deg]"]) for r in h) if h else float("nan")))

ref = results[0]
# θ_max sits on the opening stop (92.82°) for every scheme, so accuracy is also measured as the
# largest angle difference to monolithic backward Euler over the steps both reached (same Δt,
# same times), and the time of arrival on the stop.
UPPER = max(ref["theta"])


def arrival(r):
    return next((t for t, th in zip(r["time"], r["theta"]) if th >= UPPER - 1e-6), float("nan"))


for r in results:
    n = min(len(r["theta"]), len(ref["theta"]))
    r["max_dtheta"] = max(abs(a - b) for a, b in zip(r["theta"][:n], ref["theta"][:n])) if n else float("nan")
lines = ["# One cycle of aortic_rigid_ch7_blood, monolithic against partitioned", "",
         "Same mesh, fluid solver and Newton settings (modified Newton, tolerance 1e-10); run one after the other.", "",
         "| coupling | θ_max [deg] | max \\|θ − θ_BE\\| over the cycle [deg] | on the stop at [s] | steps | fluid solves / step "
         "| Newton its / step | factorizations | wall [s] | wall / monolithic BE |",
         "|---|---|---|---|---|---|---|---|---|---|"]
table = []
for r in results:
    s = r["s"]
    steps = max(r["steps"], 1)
    wall = s.get("wall_seconds", float("nan"))
    status = "" if r["ok"] else f" (failed at t = {r['t_end']:.4f} s)"
    row = dict(coupling=r["label"] + status, theta_max_deg=r["theta_max"], max_dtheta_deg=r["max_dtheta"],
               t_on_stop=arrival(r),
               steps=r["steps"], fluid_solves_per_step=s.get("fluid_solves", float("nan")) / steps,
               newton_per_step=s.get("newton_iterations", float("nan")) / steps,
               factorizations=s.get("factorizations", float("nan")), wall_seconds=wall,
               wall_ratio=wall / ref["s"].get("wall_seconds", float("nan")))
    table.append(row)
    lines.append(f"| {row['coupling']} | {row['theta_max_deg']:.3f} | {row['max_dtheta_deg']:.3f} | "
                 f"{row['t_on_stop']:.4f} | {row['steps']} | "
                 f"{row['fluid_solves_per_step']:.2f} | {row['newton_per_step']:.2f} | {row['factorizations']:.0f} | "
                 f"{wall:.1f} | {row['wall_ratio']:.2f} |")
for r in results:
    if not r["ok"]:
        lines += ["", f"{r['label']}: {r['error']}"]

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
