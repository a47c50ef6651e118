#!/usr/bin/python3
"""θ(t') of a TU/e run (history.csv of build/validation/tue_opening) with the two published
peaks (REFERENCE.md §3: the only numeric TU/e data in the thesis), written as angle.png.

    /usr/bin/python3 validation/tue/plot_angle.py RUN_DIR
"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run = Path(sys.argv[1] if len(sys.argv) > 1 else "out/tue_opening")
d = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
t, theta = d["time_s"], d["theta_deg"]
i = int(np.argmax(theta))
fig, ax = plt.subplots(figsize=(8, 4.5))
ax.plot(t, theta, label=f"ValveFSI, monolithic (max {theta[i]:.1f}° at {t[i]:.2f} s)")
ax.plot([0.95], [85.5], "ks", label="TU/e experiment, CCD (85.5° at 0.95 s)")
ax.plot([0.88], [93.2], "r^", label="thesis, Fluent partitioned (93.2° at 0.88 s)")
remeshed = d["remeshed"] > 0
ax.plot(t[remeshed], theta[remeshed], "|", color="gray", ms=8, label="remesh")
ax.set_xlabel("shifted time t' [s]")
ax.set_ylabel("leaflet angle θ [deg] (from the downward vertical)")
ax.set_title("TU/e rigid leaflet; reference points are third-cycle values")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(run / "angle.png", dpi=120)
print(f"theta_max = {theta[i]:.2f} deg at t' = {t[i]:.3f} s; plot: {run / 'angle.png'}")
