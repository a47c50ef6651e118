#!/usr/bin/python3
"""Plots of a convergence study folder written by `valvefsi study` (study.csv, levels.csv,
runs/*/history.csv):

  study_OUTPUT.png  every family's output against its level size h, with the Richardson
                    extrapolated value and the fine-level GCI band;
  study_curves_FAMILY.png  the history column of the study's `curve` (if any) for each level.

    /usr/bin/python3 scripts/plot_study.py STUDY_DIR
"""
import csv
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out = Path(sys.argv[1])
rows = list(csv.DictReader(open(out / "study.csv")))
levels = list(csv.DictReader(open(out / "levels.csv")))
outputs = sorted({r["output"] for r in rows})
for key in outputs:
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
        ax.set_title(f"{r['family']}: p = {float(r['order']):.2f}", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel(key)
    fig.tight_layout()
    fig.savefig(out / f"study_{key}.png", dpi=110)
    plt.close(fig)

curve_file = out / "curve_orders.csv"
if curve_file.exists():
    curves = list(csv.DictReader(open(curve_file)))
    for c in curves:
        fam, col = c["family"], c["column"]
        fig, ax = plt.subplots(figsize=(9, 4))
        for lv in sorted((l for l in levels if l["family"] == fam), key=lambda l: -float(l["spacing"])):
            d = np.genfromtxt(out / lv["run"] / "history.csv", delimiter=",", names=True)
            names = d.dtype.names
            # genfromtxt mangles "theta [deg]" into theta_deg
            name = [n for n in names if n.startswith(col.split(" ")[0]) and n.endswith(col.split("[")[-1].rstrip("]"))]
            ax.plot(d["time_s"], d[name[0]], lw=1, label=f"{lv['parameter']} = {lv['value']}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(col)
        ax.set_title(f"{fam}: whole-curve order p = {float(c['order']):.2f}", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / f"study_curves_{fam}.png", dpi=110)
        plt.close(fig)
print(f"plots in {out}")
