#!/usr/bin/python3
"""Compare valvefsi runs of the Schäfer–Turek cylinder benchmarks with the reference values.

    compare.py OUTDIR            every case folder below OUTDIR (2d1, 2d2, 2d3_dt*, ...);
                                 writes OUTDIR/report.md and OUTDIR/*.png
    compare.py CASEDIR           one case folder (contains summary.json); report.md and plots
                                 go into CASEDIR
    compare.py --mesh-study DIR  2D-1 runs in DIR/*/: table of unknowns vs relative errors
    --out DIR                    write report.md and the plots into DIR instead (e.g. to
                                 leave a run folder untouched)
    --strict                     exit status 1 when a check fails (default: 0 unless a run is
                                 missing or failed)

The case of a folder (2D-1, 2D-2, 2D-3) is recognised from its case.toml: steady -> 2D-1,
sine inflow -> 2D-3, otherwise 2D-2. Needs numpy and matplotlib (/usr/bin/python3).
Reference values: /work/shared/data/benchmarks.md (see validation/README.md).
"""
import argparse
import csv
import json
import math
import sys
import tomllib
from pathlib import Path

# --- reference values and acceptance bounds ---------------------------------------------
# 2D-1: FEATFLOW reference (as quoted in benchmarks.md); bound = max relative error.
REF_2D1 = [
    ("c_D", "drag_coefficient", 5.57953523384, 1e-4),
    ("c_L", "lift_coefficient", 0.010618948146, 1e-2),
    ("Δp", "pressure_difference", 0.11752016697, 1e-3),
]
# 2D-3: John (2004) reference; bound = max relative error.
REF_2D3 = {
    "cd_max": 2.950921575, "t_cd_max": 3.93625,
    "cl_max": 0.47795, "t_cl_max": 5.693125,
    "dp_end": -0.1116,
}
BOUND_2D3 = {"cd_max": 5e-3, "cl_max": 3e-2, "dp_end": 3e-2}
# 2D-2: 1996 intervals (the finer circulating values are unconfirmed, see benchmarks.md).
INT_2D2 = {"cd_max": (3.22, 3.24), "cl_max": (0.99, 1.01), "st": (0.295, 0.305), "dp": (2.46, 2.50)}
T_END_2D3 = 8.0


def read_history(d):
    with open(d / "history.csv") as f:
        r = csv.reader(f)
        head = next(r)
        rows = [[float(x) for x in row] for row in r if row]
    cols = {h: [row[i] for row in rows] for i, h in enumerate(head)}
    return cols


def col(h, name):
    for k in h:
        if k == name or k.split(" [")[0] == name:
            return h[k]
    raise KeyError(name)


def classify(d):
    case = tomllib.loads((d / "case.toml").read_text())
    if case["time"]["scheme"] == "steady":
        return "2D-1"
    if any(b.get("time_function") == "sine" for b in case.get("boundary", {}).values()):
        return "2D-3"
    return "2D-2"


def rel(ours, ref):
    return abs(ours - ref) / abs(ref)


def fmt(x, p=6):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:.{p}g}"


class Table:
    def __init__(self, title, head):
        self.title, self.head, self.rows = title, head, []

    def add(self, *row):
        self.rows.append([str(c) for c in row])

    def text(self):
        w = [max(len(self.head[i]), *(len(r[i]) for r in self.rows)) if self.rows else len(self.head[i])
             for i in range(len(self.head))]
        line = lambda r: "  ".join(c.ljust(w[i]) for i, c in enumerate(r))
        return "\n".join([self.title, line(self.head), line(["-" * x for x in w])] + [line(r) for r in self.rows])

    def markdown(self):
        out = [f"### {self.title}", "", "| " + " | ".join(self.head) + " |", "|" + "---|" * len(self.head)]
        out += ["| " + " | ".join(r) + " |" for r in self.rows]
        return "\n".join(out)


def info_line(name, s):
    parts = [f"{s.get('dofs', '?')} unknowns"]
    if "steps" in s:
        parts.append(f"{s['steps']} steps to t = {s.get('end_time', float('nan')):.4g} s")
    parts.append(f"{s.get('newton_iterations', '?')} Newton its, {s.get('factorizations', '?')} factorizations")
    parts.append(f"wall {s.get('wall_seconds', float('nan')):.1f} s")
    return f"{name}: " + ", ".join(parts)


def check_2d1(name, d, s):
    t = Table(f"2D-1 steady, Re 20 — {name}", ["quantity", "ours", "reference", "rel. error", "bound", "result"])
    ok = True
    for label, key, ref, bound in REF_2D1:
        v = s.get(key)
        e = rel(v, ref) if v is not None else float("inf")
        p = e <= bound
        ok &= p
        t.add(label, fmt(v, 9), fmt(ref, 9), f"{e:.2e}", f"{bound:.0e}", "pass" if p else "FAIL")
    return t, ok, []


def check_2d3(name, d, s, notes):
    h = read_history(d)
    tt, cd, cl, dp = col(h, "time"), col(h, "drag_coefficient"), col(h, "lift_coefficient"), col(h, "pressure_difference")
    t = Table(f"2D-3 unsteady, Re 0–100–0 — {name}", ["quantity", "ours", "reference", "rel. error", "bound", "result"])
    ok = True
    kd = max(range(len(cd)), key=cd.__getitem__)
    kl = max(range(len(cl)), key=cl.__getitem__)
    complete = abs(tt[-1] - T_END_2D3) < 1e-6
    if not complete:
        notes.append(f"{name}: run ends at t = {tt[-1]:.4g} s < {T_END_2D3} s: the 2D-3 checks cannot pass.")
    for label, key, v in [("c_D,max", "cd_max", cd[kd]), ("c_L,max", "cl_max", cl[kl]), ("Δp(t=8)", "dp_end", dp[-1])]:
        ref = REF_2D3[key]
        e = rel(v, ref)
        p = e <= BOUND_2D3[key] and complete
        ok &= p
        t.add(label, fmt(v, 7), fmt(ref, 7), f"{e:.2e}", f"{BOUND_2D3[key]:.1e}", "pass" if p else "FAIL")
    t.add("t(c_D,max) [s]", fmt(tt[kd], 6), fmt(REF_2D3["t_cd_max"], 6), f"{abs(tt[kd] - REF_2D3['t_cd_max']):.3g} s abs", "—", "info")
    t.add("t(c_L,max) [s]", fmt(tt[kl], 6), fmt(REF_2D3["t_cl_max"], 6), f"{abs(tt[kl] - REF_2D3['t_cl_max']):.3g} s abs", "—", "info")
    if complete and dp[-1] * REF_2D3["dp_end"] < 0:
        notes.append(f"{name}: Δp(8) has the opposite sign of the reference (sign convention?).")
    return t, ok, [("2D-3", name, tt, cd, cl, dp)]


def check_2d2(name, d, s, notes):
    h = read_history(d)
    tt, cd, cl, dp = col(h, "time"), col(h, "drag_coefficient"), col(h, "lift_coefficient"), col(h, "pressure_difference")
    t = Table(f"2D-2 periodic, Re 100 — {name}", ["quantity", "ours", "1996 interval", "rel. error (to midpoint)", "bound", "result"])
    ok = True
    st = s.get("strouhal_number")
    period = s.get("lift_period")
    vals = {"cd_max": s.get("drag_coefficient_max_last_period"), "cl_max": s.get("lift_coefficient_max_last_period"), "st": st}
    # Δp at t0 + period/2, t0 = instant of the largest c_L of the last period (benchmark definition).
    dpv = None
    if period and math.isfinite(period):
        k0 = [k for k in range(len(tt)) if tt[k] >= tt[-1] - period - 1e-12]
        if k0:
            kmax = max(k0, key=cl.__getitem__)
            t1 = tt[kmax] + period / 2
            if t1 > tt[-1]:
                t1 -= period
            import numpy as np
            dpv = float(np.interp(t1, tt, dp))
    else:
        notes.append(f"{name}: no periodic regime found (fewer than three lift periods in the second half of the run).")
    vals["dp"] = dpv
    for label, key in [("c_D,max (last period)", "cd_max"), ("c_L,max (last period)", "cl_max"), ("St", "st"), ("Δp(t0+T/2)", "dp")]:
        lo, hi = INT_2D2[key]
        v = vals[key]
        mid = 0.5 * (lo + hi)
        e = rel(v, mid) if v is not None and math.isfinite(v) else float("nan")
        if key == "dp":
            t.add(label, fmt(v, 6), f"[{lo}, {hi}]", fmt(e, 3), "—", "info")
            continue
        p = v is not None and math.isfinite(v) and lo <= v <= hi
        ok &= p
        t.add(label, fmt(v, 6), f"[{lo}, {hi}]", fmt(e, 3), "in interval", "pass" if p else "FAIL")
    return t, ok, [("2D-2", name, tt, cd, cl, dp)]


def plot(series, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    files = []
    s3 = [x for x in series if x[0] == "2D-3"]
    if s3:
        fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
        for _, name, tt, cd, cl, dp in s3:
            ax[0].plot(tt, cd, label=name, lw=1)
            ax[1].plot(tt, cl, label=name, lw=1)
            ax[2].plot(tt, dp, label=name, lw=1)
        ax[0].plot(REF_2D3["t_cd_max"], REF_2D3["cd_max"], "kx", ms=9, label="reference max (John 2004)")
        ax[1].plot(REF_2D3["t_cl_max"], REF_2D3["cl_max"], "kx", ms=9, label="reference max (John 2004)")
        ax[2].plot(T_END_2D3, REF_2D3["dp_end"], "kx", ms=9, label="reference Δp(8)")
        for a, y in zip(ax, ["c_D", "c_L", "Δp [Pa]"]):
            a.set_ylabel(y)
            a.grid(alpha=0.3)
            a.legend(fontsize=8)
        ax[2].set_xlabel("t [s]")
        ax[0].set_title("Schäfer–Turek 2D-3")
        fig.tight_layout()
        f = outdir / "2d3_coefficients.png"
        fig.savefig(f, dpi=110)
        plt.close(fig)
        files.append(f)
    for _, name, tt, cd, cl, dp in [x for x in series if x[0] == "2D-2"]:
        fig, ax = plt.subplots(figsize=(8, 3.5))
        ax.plot(tt, cl, lw=0.8, label=name)
        for y in INT_2D2["cl_max"]:
            ax.axhline(y, color="k", ls=":", lw=0.8)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("c_L")
        ax.set_title("Schäfer–Turek 2D-2 lift (dotted: 1996 interval of c_L,max)")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        f = outdir / f"2d2_lift_{name.replace('/', '_')}.png"
        fig.savefig(f, dpi=110)
        plt.close(fig)
        files.append(f)
    return files


def case_dirs(root):
    if (root / "summary.json").exists():
        return [(root.name, root)]
    return sorted((str(p.parent.relative_to(root)), p.parent) for p in root.glob("*/summary.json"))


def compare(root, strict, dest=None):
    dest = dest or root
    dest.mkdir(parents=True, exist_ok=True)
    tables, notes, series, infos = [], [], [], []
    all_ok, broken = True, False
    dirs = case_dirs(root)
    if not dirs:
        print(f"compare.py: no summary.json in {root} or its subfolders", file=sys.stderr)
        return 1
    for name, d in dirs:
        s = json.loads((d / "summary.json").read_text())
        if s.get("status") != "completed":
            notes.append(f"{name}: run {s.get('status')}: {s.get('error', '')}")
            broken = True
            continue
        kind = classify(d)
        infos.append(info_line(name, s))
        if kind == "2D-1":
            t, ok, ser = check_2d1(name, d, s)
        elif kind == "2D-3":
            t, ok, ser = check_2d3(name, d, s, notes)
        else:
            t, ok, ser = check_2d2(name, d, s, notes)
        tables.append(t)
        series += ser
        all_ok &= ok
    files = plot(series, dest)
    text = "\n\n".join(t.text() for t in tables)
    print(text)
    print()
    for x in infos + notes:
        print(x)
    for f in files:
        print(f"plot: {f}")
    md = ["# Schäfer–Turek cylinder benchmarks: comparison", "",
          f"Runs in `{root}`. Reference values: /work/shared/data/benchmarks.md "
          "(2D-1 FEATFLOW, 2D-2 Schäfer & Turek 1996 intervals, 2D-3 John 2004).", ""]
    md += ["\n\n".join(t.markdown() for t in tables), "", "## Runs", ""] + [f"- {x}" for x in infos]
    if notes:
        md += ["", "## Notes", ""] + [f"- {x}" for x in notes]
    if files:
        md += ["", "## Plots", ""] + [f"![{f.stem}]({f.name})" for f in files]
    (dest / "report.md").write_text("\n".join(md) + "\n")
    print(f"report: {dest / 'report.md'}")
    print("overall:", "all checks pass" if all_ok and not broken else "some checks FAIL")
    if broken:
        return 1
    return 1 if (strict and not all_ok) else 0


def mesh_study(root, dest=None):
    dest = dest or root
    dest.mkdir(parents=True, exist_ok=True)
    rows = []
    for name, d in case_dirs(root):
        s = json.loads((d / "summary.json").read_text())
        if s.get("status") != "completed":
            print(f"{name}: run {s.get('status')}", file=sys.stderr)
            continue
        case = tomllib.loads((d / "case.toml").read_text())
        cc = case["mesh"].get("channel_cylinder", {})
        rows.append((s["dofs"], name, cc, s))
    if not rows:
        print(f"compare.py: no completed runs in {root}", file=sys.stderr)
        return 1
    rows.sort(key=lambda r: r[0])
    t = Table("2D-1 mesh study (relative errors vs FEATFLOW reference)",
              ["unknowns", "run", "h_far", "h_cylinder", "h_wake", "c_D err", "c_L err", "Δp err", "wall [s]"])
    for dofs, name, cc, s in rows:
        errs = [rel(s[key], ref) for _, key, ref, _ in REF_2D1]
        t.add(dofs, name, fmt(cc.get("h_far"), 4), fmt(cc.get("h_cylinder"), 4), fmt(cc.get("h_wake"), 4),
              *(f"{e:.2e}" for e in errs), f"{s['wall_seconds']:.1f}")
    print(t.text())
    print("bounds: c_D 1e-4, c_L 1e-2, Δp 1e-3")
    md = ["# 2D-1 mesh study", "", t.markdown(), "", "Bounds: c_D 1e-4, c_L 1e-2, Δp 1e-3 (relative).", ""]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        n = [r[0] for r in rows]
        for label, key, ref, bound in REF_2D1:
            ax.loglog(n, [rel(r[3][key], ref) for r in rows], "o-", label=label)
        ax.set_xlabel("unknowns")
        ax.set_ylabel("relative error")
        ax.grid(alpha=0.3, which="both")
        ax.legend()
        fig.tight_layout()
        fig.savefig(dest / "mesh_study.png", dpi=110)
        md.append("![mesh study](mesh_study.png)")
    except ImportError:
        pass
    (dest / "report.md").write_text("\n".join(md) + "\n")
    print(f"report: {dest / 'report.md'}")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", type=Path)
    ap.add_argument("--mesh-study", action="store_true")
    ap.add_argument("--strict", action="store_true")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    if a.mesh_study:
        return mesh_study(a.dir, a.out)
    return compare(a.dir, a.strict, a.out)


if __name__ == "__main__":
    sys.exit(main())
