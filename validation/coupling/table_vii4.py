#!/usr/bin/python3
"""Table VII.4 of the thesis (REFERENCE.md §2.2): the partitioned subiteration residual
|M − Iθ̈| [N m/m] in one time step of the chapter VII valve (blood, I = 1.9545e-6, backward
Euler, Δt = 2.45 ms) for each subiteration strategy, beside the thesis's, and ValveFSI's
monolithic Newton history at the same step.

The run goes monolithically to the step before t (default 2.695 s, the thesis's worst step,
θ = 0.6612 rad there); each strategy then restarts from that checkpoint for the one step:
  explicit coupling in the subiterations (relaxed, ω = 1), relaxed ω = 0.05, 0.025, 0.005,
  dM/dθ̈ with δ = 1e-7, 1e-3, 0.1, 1, 1e5 rad/s², and monolithic full Newton.
Every strategy gets 8 fluid solves and no convergence test (relative drop 1e-14), so the
history shows what the iteration does; a row says where it would have met the thesis's
3-decade test. The critical ω = 2/(1 − (dM/dθ̈)/I) from the δ = 0.1 run is printed.

    /usr/bin/python3 validation/coupling/table_vii4.py [OUT] [--at T ...] [--set KEY=VALUE ...]

Writes OUT/table_vii4.md (default OUT: validation/coupling/out). About 4 min.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common  # noqa: E402
from common import CH7_BLOOD, copy_run, rows, run  # noqa: E402

args = sys.argv[1:]
times = []
while "--at" in args:
    k = args.index("--at")
    times.append(float(args[k + 1]))
    del args[k:k + 2]
sys.argv[1:] = args
out, extra = common.parse_args("table_vii4.py [OUT] [--at T ...] [--set KEY=VALUE ...]")
times = times or [2.695]
I, DT = 1.9545e-6, 0.00245
THESIS = {
    "explicit (ω = 1)": "4.918e-4, 1.177e-2, 3.378e-1, crash",
    "relaxed ω = 0.05": "1.119e-5, 1.583e-5, 2.313e-5, 3.360e-5 (diverges)",
    "relaxed ω = 0.025": "1.121e-5, 2.431e-6, 5.267e-7, 1.148e-7",
    "relaxed ω = 0.005": "1.123e-5, 8.493e-6, 6.428e-6, 4.865e-6 (very slow)",
    "dM/dθ̈, δ = 1e-7": "1.2944e-5, 6.2502e-4 (diverges)",
    "dM/dθ̈, δ = 1e-3": "1.3294e-5, 3.0894e-8",
    "dM/dθ̈, δ = 0.1": "1.122e-5, 3.740e-7",
    "dM/dθ̈, δ = 1": "1.122e-5, 7.142e-7",
    "dM/dθ̈, δ = 1e5": "crash",
}
PROBE = ["time.max_step_cuts=0", "coupling.relative_drop=1e-14", "coupling.max_subiterations=8"]
STRATEGIES = [("explicit (ω = 1)", ['coupling.mode="relaxed"', "coupling.omega=1"])]
STRATEGIES += [(f"relaxed ω = {w:g}", ['coupling.mode="relaxed"', f"coupling.omega={w}"]) for w in (0.05, 0.025, 0.005)]
STRATEGIES += [(f"dM/dθ̈, δ = {d}", ['coupling.mode="derivative"', f"coupling.delta={d}"])
               for d in ("1e-7", "1e-3", "0.1", "1", "1e5")]

lines = ["# Table VII.4: subiteration residual |M − Iθ̈| [N m/m] in one step, blood, backward Euler", ""]
for t in times:
    steps_before = round(t / DT) - 1
    base = out / f"vii4_to_{t:g}"
    if not (base / "checkpoint.bin").exists() or abs(float(rows(base / "history.csv")[-1]["time [s]"]) - steps_before * DT) > 1e-9:
        print(f"table_vii4: monolithic run to t = {steps_before * DT:.5f} s ...", flush=True)
        run(CH7_BLOOD, base, [f"time.end={steps_before * DT:.10g}", "output.fields_every=0",
                              "output.checkpoint_every=100000"] + extra)
    h = rows(base / "history.csv")[-1]
    lines += [f"## Step to t = {t:g} s (from θ = {float(h['theta [rad]']):.4f} rad, θ̇ = {float(h['theta_dot [rad/s]']):.3f} rad/s)",
              "", "| strategy | |M − Iθ̈| per fluid solve (ours) | 3-decade test met at solve | thesis, it 1–4 |",
              "|---|---|---|---|"]
    critical = None
    for label, sets in STRATEGIES:
        o = out / f"vii4_{t:g}_{label.replace(' ', '').replace('/', '').replace('=', '')}"
        copy_run(base, o)
        code, err = run(CH7_BLOOD, o, [f"time.end={t:.10g}"] + PROBE + sets + extra, restart=True, check=False)
        c = [r for r in rows(o / "coupling.csv") if abs(float(r["time [s]"]) - t) < 1e-9]
        res = [abs(float(r["residual [N m/m]"])) for r in c]
        met = next((k + 1 for k in range(1, len(res)) if res[k] <= 1e-3 * res[0]), None)
        text = ", ".join(f"{v:.3e}" for v in res)
        if code != 0 and len(res) < 8:
            text += ", crash (" + err.split("partitioned coupling: ")[-1][:100] + ")"
        if label == "dM/dθ̈, δ = 0.1" and c:
            D = float(c[0]["dM_dthetaddot [kg m2/m]"])
            critical = (D, 2 / (1 - D / I))
        lines.append(f"| {label} | {text} | {met or 'no'} | {THESIS[label]} |")
    # The monolithic Newton history of the same step, full Newton (quadratic).
    o = out / f"vii4_{t:g}_monolithic"
    copy_run(base, o)
    run(CH7_BLOOD, o, [f"time.end={t:.10g}", "newton.reuse_factorization=false"] + extra, restart=True)
    n = [r for r in rows(o / "newton.csv") if int(r["step"]) == steps_before + 1]
    lines.append("| monolithic Newton (ValveFSI), ‖F‖ of the coupled system | "
                 + ", ".join(f"{float(r['residual_norm']):.3e}" for r in n) + " | — | — |")
    if critical:
        lines += ["", f"dM/dθ̈ = {critical[0]:.4g} kg m²/m = {critical[0] / I:.1f} I here: relaxed subiterations converge "
                  f"iff ω < 2/(1 − (dM/dθ̈)/I) = {critical[1]:.4f}."]
    lines.append("")
(out / "table_vii4.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
