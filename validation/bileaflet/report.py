#!/usr/bin/python3
"""The bileaflet valve (ATS Open Pivot 22 mm, REFERENCE.md §5) in the straight and the
expanding conduit, three cardiac cycles each, beside the thesis's 3D results
(../shared/data/ats_seed_results.csv): the valve's timing (time to open, time at the open
stop, closing time, cycle time), the mean angle in forward flow, the peak pressure drop over
3 cm, the EOA, the closing and leakage volumes, and the remeshes per cycle.

Runs (both at once, each the shipped case with --set overrides):
  straight   cases/bileaflet_2d_straight.toml   aortic waveform, 80 mmHg closed phase
  expanding  cases/bileaflet_2d_expanding.toml  mitral waveform, 100 mmHg closed phase
with mesh.size_scale = SCALE (default 1.5) and time.end = 3 s.

    /usr/bin/python3 validation/bileaflet/report.py [OUT] [--reuse] [--report-only] [--scale S]

--reuse keeps finished runs (a run folder with summary.json) and restarts stopped ones from
their checkpoint; --report-only reports on the folders as they are (the full cycles both
runs have). Writes OUT/report.md, angles.png, cycles.csv (default OUT:
validation/bileaflet/out). About an hour on 2 cores at the default scale.

Definitions, per cycle [c − 1, c) s and per leaflet (φ its angle from the valve plane):
  time to open       from the cycle's start to φ first within 0.5° of its cycle maximum;
  time at the stop   the time φ spends within 0.5° of that maximum;
  closing time       from the last time within 0.5° of the maximum to the seat (the leaflet
                     on the housing), or to the cycle's end if it does not seat;
  cycle time         their sum, as the thesis's Table IX.1 adds them;
  mean angle         φ averaged over the steps with forward flow (time-weighted).
The indices (Δp, EOA, volumes) are the run's last cycle, from summary.json.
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
args = sys.argv[1:]
reuse = "--reuse" in args
report_only = "--report-only" in args
args = [a for a in args if a not in ("--reuse", "--report-only")]
scale = "1.5"
if "--scale" in args:
    i = args.index("--scale")
    scale = args[i + 1]
    del args[i : i + 2]
out = Path(args[0]) if args else here / "out"
out.mkdir(parents=True, exist_ok=True)

CASES = {"straight": repo / "cases/bileaflet_2d_straight.toml", "expanding": repo / "cases/bileaflet_2d_expanding.toml"}
CYCLES = 3
SEED = repo.parent / "shared/data/ats_seed_results.csv"


def run_all():
    procs = []
    for name, case in CASES.items():
        d = out / name
        if reuse and (d / "summary.json").exists() and json.load(open(d / "summary.json")).get("status") == "completed":
            continue
        cmd = [exe, "run", str(case), "--out", str(d), "--quiet", "--set", f"mesh.size_scale={scale}",
               "--set", f"time.end={CYCLES}.0"]
        if reuse and (d / "checkpoint.bin").exists():
            cmd.append("--restart")
        procs.append((name, subprocess.Popen(cmd)))
    for name, pr in procs:
        if pr.wait() != 0:  # reported with the cycles it completed
            print(f"report.py: the {name} run failed (see {out / name}/summary.json)", file=sys.stderr)


def history(name):
    with open(out / name / "history.csv") as f:
        rows = list(csv.DictReader(f))
    col = lambda k: np.array([float(r[k]) for r in rows])  # noqa: E731
    t = col("time [s]")
    return {
        "t": t,
        "dt": col("dt [s]"),
        "phi": [col("q0 [deg]"), 180.0 - col("q1 [deg]")],
        "u": col("inflow_velocity [m/s]"),
        "seated": col("seated"),
    }


def leaflet_cycle(t, dt, phi, u, seat, c):
    """Timing of one leaflet in cycle c (1-based): returns a dict."""
    m = (t > c - 1) & (t <= c + 1e-9)
    tc, dtc, pc, uc = t[m], dt[m], phi[m], u[m]
    top = pc.max()
    near = pc >= top - 0.5
    first = tc[np.argmax(near)]
    last = tc[len(near) - 1 - np.argmax(near[::-1])]
    after = (tc > last) & (pc <= seat + 0.01)
    seated = tc[np.argmax(after)] if after.any() else None
    fwd = uc > 0
    return {
        "max_deg": top,
        "t_open": first - (c - 1),
        "t_at_max": float(np.sum(dtc[near])),
        "t_closing": (seated if seated is not None else c) - last,
        "seated_at": None if seated is None else seated - (c - 1),
        "mean_fwd_deg": float(np.sum(pc[fwd] * dtc[fwd]) / np.sum(dtc[fwd])),
    }


def seed_values():
    vals = {}
    with open(SEED) as f:
        for r in csv.reader(line for line in f if not line.startswith("#")):
            if r and r[0] != "chapter":
                vals[(r[0], r[1], r[2])] = float(r[3])
    return vals


def main():
    if not report_only:
        run_all()
    seed = seed_values()
    seat = 25.5333  # the housing seat of contact.min_gap = 5.5e-5 m (test_bileaflet_contact)
    res, summ, remesh, last = {}, {}, {}, {}
    for name in CASES:
        h = history(name)
        f = out / name / "summary.json"
        summ[name] = json.load(open(f)) if f.exists() else {"status": "still running"}
        # The cycles the run reached; the last one may be partial (a stopped or running run).
        reached = min(CYCLES, int(np.ceil(h["t"][-1] - 1e-9)))
        full = min(CYCLES, int(h["t"][-1] + 1e-9))
        last[name] = max(1, full)  # the table's cycle: the last complete one, or the partial first
        res[name] = [[leaflet_cycle(h["t"], h["dt"], h["phi"][k], h["u"], seat, c) for k in range(2)]
                     for c in range(1, reached + 1)]
        with open(out / name / "remeshes.csv") as f:
            times = [float(r["time [s]"]) for r in csv.DictReader(f)]
        remesh[name] = [sum(1 for x in times if c - 1 <= x < c) for c in range(1, reached + 1)]
        res[name + "_h"] = h

    with open(out / "cycles.csv", "w") as f:
        w = csv.writer(f)
        w.writerow(["case", "cycle", "leaflet", "max_deg", "t_open_s", "t_at_max_s", "t_closing_s", "seated_at_s",
                    "mean_fwd_deg", "remeshes"])
        for name in CASES:
            for c in range(last[name]):
                for k, leaf in enumerate(["upper", "lower"]):
                    r = res[name][c][k]
                    w.writerow([name, c + 1, leaf, f"{r['max_deg']:.3f}", f"{r['t_open']:.4f}", f"{r['t_at_max']:.4f}",
                                f"{r['t_closing']:.4f}", "" if r["seated_at"] is None else f"{r['seated_at']:.4f}",
                                f"{r['mean_fwd_deg']:.2f}", remesh[name][c]])

    def pair(name, key, fmt="{:.3f}"):
        r = res[name][last[name] - 1]
        return " / ".join(fmt.format(r[k][key]) for k in range(2))

    def cyc(name):
        r = res[name][last[name] - 1]
        return " / ".join(f"{r[k]['t_open'] + r[k]['t_at_max'] + r[k]['t_closing']:.3f}" for k in range(2))

    def s(name, key, fmt="{:.3g}"):
        v = summ[name].get(key)
        return "—" if v is None else fmt.format(v)

    def th(ch, key, fmt="{:g}"):
        a, b = seed.get((ch, "straight", key)), seed.get((ch, "expanding", key))
        return " / ".join("—" if v is None else fmt.format(v) for v in (a, b))

    L = []
    L.append(f"# The bileaflet valve, straight and expanding conduit (mesh.size_scale = {scale})\n")
    for name in CASES:
        t_end = res[name + "_h"]["t"][-1]
        L.append(f"- {name}: run to t = {t_end:.4f} s; the table shows cycle {last[name]}"
                 f"{' (partial)' if t_end < last[name] - 1e-9 else ''}.")
    L.append("")
    for name in CASES:
        status, t_end = summ[name].get("status"), res[name + "_h"]["t"][-1]
        if status == "still running":
            L.append(f"**The {name} run is still running** (at t = {t_end:.4f} s; its indices come with its end).\n")
        elif status != "completed":
            L.append(f"**The {name} run stopped at t = {t_end:.4f} s: {summ[name].get('error', status)}** "
                     f"(its indices are not in summary.json).\n")
    L.append(f"Two numbers are the upper / lower leaflet. Thesis: 3D, half valve by symmetry, "
             "95 % leaflets, opening limited to 80° (REFERENCE.md §5); ch. IX for the timing, ch. X for the "
             "indices. The straight conduit has the aortic inflow, the expanding one the mitral inflow, as in "
             "the thesis's ch. X.\n")
    L.append("| figure | straight | expanding | thesis straight / expanding |")
    L.append("|---|---|---|---|")
    L.append(f"| time to open [s] | {pair('straight', 't_open')} | {pair('expanding', 't_open')} | {th('IX', 'dt_opening')} |")
    L.append(f"| time at the open stop [s] | {pair('straight', 't_at_max')} | {pair('expanding', 't_at_max')} | "
             f"{th('IX', 'dt_max_opening')} |")
    L.append(f"| closing time [s] | {pair('straight', 't_closing')} | {pair('expanding', 't_closing')} | "
             f"{th('IX', 'dt_closing')} |")
    L.append(f"| cycle time [s] | {cyc('straight')} | {cyc('expanding')} | {th('IX', 'dt_cycle')} |")
    L.append(f"| largest angle [°] | {pair('straight', 'max_deg', '{:.2f}')} | {pair('expanding', 'max_deg', '{:.2f}')} | "
             f"80 (limit) |")
    L.append(f"| mean angle in forward flow [°] | {pair('straight', 'mean_fwd_deg', '{:.1f}')} | "
             f"{pair('expanding', 'mean_fwd_deg', '{:.1f}')} | {th('IX', 'theta_mean_forward_flow')} |")
    L.append(f"| peak Δp over 3 cm [mmHg] | {s('straight', 'dp_max_mmHg')} | {s('expanding', 'dp_max_mmHg')} | "
             f"{th('X', 'dp_max_3cm')} (ch. X), {th('IX', 'dp_max')} (ch. IX) |")
    L.append(f"| mean Δp in forward flow [mmHg] | {s('straight', 'dp_mean_forward_mmHg')} | "
             f"{s('expanding', 'dp_mean_forward_mmHg')} | {th('X', 'dp_mean_3cm')} |")
    L.append(f"| EOA continuity [cm²] | {s('straight', 'eoa_continuity_cm2')} | {s('expanding', 'eoa_continuity_cm2')} | "
             f"{th('X', 'eoa_continuity')} |")
    L.append(f"| EOA Gorlin [cm²] | {s('straight', 'eoa_gorlin_cm2')} | {s('expanding', 'eoa_gorlin_cm2')} | "
             f"{th('X', 'eoa_gorlin')} |")
    L.append(f"| stroke volume [ml] | {s('straight', 'stroke_volume_ml')} | {s('expanding', 'stroke_volume_ml')} | — |")
    L.append(f"| closing volume [ml] | {s('straight', 'closing_volume_ml')} | {s('expanding', 'closing_volume_ml')} | — |")
    L.append(f"| leakage volume [ml] | {s('straight', 'leakage_volume_ml')} | {s('expanding', 'leakage_volume_ml')} | — |")
    L.append(f"| regurgitation [%] | {s('straight', 'regurgitation_percent')} | {s('expanding', 'regurgitation_percent')} | — |")
    L.append(f"| remeshes per cycle | {', '.join(map(str, remesh['straight']))} | "
             f"{', '.join(map(str, remesh['expanding']))} | — |")
    for key, label in [("steps", "steps"), ("step_cuts", "step cuts"), ("newton_iterations", "Newton iterations"),
                       ("wall_seconds", "wall time [s]"), ("min_contact_gap_m", "smallest contact gap − g_min [m]")]:
        L.append(f"| {label} | {s('straight', key)} | {s('expanding', key)} | — |")
    L.append("")
    a, b = res["straight"][last["straight"] - 1], res["expanding"][last["expanding"] - 1]
    less = [b[k]["mean_fwd_deg"] < a[k]["mean_fwd_deg"] for k in range(2)]
    shorter = [b[k]["t_at_max"] < a[k]["t_at_max"] for k in range(2)]
    L.append("Does the valve open less or shorter in the expanding conduit (the thesis's finding)? "
             f"Mean forward angle lower there: upper {less[0]}, lower {less[1]}; time at the open stop "
             f"shorter there: upper {shorter[0]}, lower {shorter[1]}.\n")
    L.append("Per-cycle values of both leaflets: `cycles.csv`.")
    (out / "report.md").write_text("\n".join(L) + "\n")

    fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for i, name in enumerate(CASES):
        h = res[name + "_h"]
        ax[i].plot(h["t"], h["phi"][0], label="upper leaflet")
        ax[i].plot(h["t"], h["phi"][1], "--", label="lower leaflet")
        ax2 = ax[i].twinx()
        ax2.plot(h["t"], h["u"], color="0.6", lw=0.8)
        ax2.set_ylabel("inlet mean velocity [m/s]", color="0.4")
        ax[i].set_ylabel("φ [°]")
        ax[i].set_title(f"bileaflet_2d_{name}")
        ax[i].legend(loc="upper right")
    ax[1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out / "angles.png", dpi=130)
    print((out / "report.md").read_text())


if __name__ == "__main__":
    main()
