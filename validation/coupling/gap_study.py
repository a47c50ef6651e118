#!/usr/bin/python3
"""The finite-element gap case (cases/gap_block.toml: a block on a prismatic joint in a 2D
channel, the thesis's 1D test of ch. VII.2 in 2D) for gap fractions a and density ratios
ρ_f/ρ_s spanning K = (ρ_f/ρ_s)(1 − a)/a (eq. VII.14) from 0.1 to 1000:

  1. K_eff of the finite-element model, measured: one dF/ds̈ step (the derivative mode's
     finite difference, backward Euler, α = 1) gives the added mass −dF/ds̈, and
     K_eff = −(dF/ds̈)/(α m). The 1D model's K counts only the fluid in the gaps; K_eff also
     holds the inertia of the flow turning into and out of the gaps and of the chambers.
  2. The spurious-mode growth factor of the monolithic solution with backward Euler, the fully
     implicit Newmark (1/2, 1, 0) and the second-order Newmark (1/4, 1/2, 1/4) body
     integrators (backward-Euler fluid, as in the thesis): from the accelerations after the
     inflow's jerk at t = 0, the differences d_n = s̈_{n+1} − s̈_n (the physical acceleration is
     nearly constant) fitted by a two-term recurrence d_{n+2} = c₁ d_{n+1} + c₀ d_n, whose
     roots are the spurious eigenvalues; compared with |λ₂,₃| of eq. VII.17 at K_eff and at K.
  3. The explicit partitioned mode (α = β = γ = 0, one fluid solve per step; stable iff K < 1)
     at Δt = 1 ms and 0.1 ms, and the monolithic solver, at every K.
  4. Relaxed subiterations at 0.9 and 1.1 × the critical ω = 2/(1 + αK_eff) of the 1D model at
     K_eff, and at 0.95 × the one at the geometric K, with the measured residual ratio per
     subiteration (1 − ω(1 + αK_eff) if the force is affine in s̈).

    /usr/bin/python3 validation/coupling/gap_study.py [OUT] [--reuse] [--set KEY=VALUE ...]

--reuse reports on the runs already in OUT instead of running them again.

Writes OUT/gap_study.md and OUT/gap_study.csv (default OUT: validation/coupling/out). About 10 min.
"""
import cmath
import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import parse_args, repo, rows, run  # noqa: E402

out, extra = parse_args("gap_study.py [OUT] [--set KEY=VALUE ...]")
CASE = repo / "cases/gap_block.toml"
H, LB, RHO_F = 0.01, 0.01, 1000.0
# (gap fraction a, density ratio ρ_f/ρ_s): K = 0.1, 1, 10, 100, 1000.
GRID = [(0.5, 0.1), (0.2, 0.25), (0.2, 2.5), (0.05, 100 / 19), (0.05, 1000 / 19)]
SCHEMES = [("backward Euler", 1.0, 1.0, 0.0), ("fully implicit Newmark", 0.5, 1.0, 0.0),
           ("second-order Newmark", 0.25, 0.5, 0.25)]
STEPS = 12


def urdf(path, gap, mass):
    hb = H - 2 * gap
    path.write_text(f"""<?xml version="1.0"?>
<robot name="gap_block_study">
  <link name="channel"/>
  <link name="block">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{mass!r}"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="{LB!r} {hb!r} 1"/></geometry></collision>
  </link>
  <joint name="slide" type="prismatic" valvefsi_initial="0">
    <parent link="channel"/><child link="block"/>
    <origin xyz="0.03 0.005 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.01" upper="0.01" effort="0" velocity="0"/>
  </joint>
</robot>
""")


def spurious(alpha, beta, gamma, K):
    d = cmath.sqrt((alpha + beta + gamma) ** 2 * K * K - 4 * K * (1 + alpha * K - beta - gamma))
    return sorted([((alpha - beta - gamma) * K + s * d) / (2 * (1 + alpha * K)) for s in (1, -1)], key=abs, reverse=True)


def growth(acc):
    """The spurious eigenvalue's modulus from the accelerations: second differences e_n of s̈
    (they remove the slowly varying physical acceleration and leave the mode c λⁿ (λ − 1)²),
    taken from the first step while |e| stays above 1e-3 of s̈ (below that is the physical
    drift, of order 1e-5 to 1e-4 here), fitted by e_{n+1} = λ e_n (one real mode) or, if that
    leaves more than 1 % unexplained and there are enough entries, by the two-term recurrence
    e_{n+2} = c₁ e_{n+1} + c₀ e_n (a complex pair), whose larger root is taken. 0 when not even
    the first two differences rise above 1e-3 of s̈: no spurious mode (killed at once)."""
    acc = np.asarray(acc)
    e = np.diff(acc, 2)
    keep = 0
    while keep < len(e) and abs(e[keep]) > 1e-3 * np.max(np.abs(acc)):
        keep += 1
    e = e[:keep]
    if len(e) < 2:
        return 0.0
    lam = np.dot(e[1:], e[:-1]) / np.dot(e[:-1], e[:-1])
    if len(e) < 4 or np.linalg.norm(e[1:] - lam * e[:-1]) <= 1e-2 * np.linalg.norm(e[1:]):
        return float(abs(lam))
    A = np.column_stack([e[1:-1], e[:-2]])
    c, *_ = np.linalg.lstsq(A, e[2:], rcond=None)
    return float(max(abs(np.roots([1.0, -c[0], -c[1]]))))


def spurious_content(acc):
    """max |Δ²s̈| / |s̈|: what is left of any spurious mode (backward Euler: the drift only)."""
    acc = np.asarray(acc)
    return float(np.max(np.abs(np.diff(acc, 2))) / np.max(np.abs(acc)))


def accelerations(o):
    return [float(r["s_ddot [m/s2]"]) for r in rows(o / "history.csv")]


table = []
for a, ratio in GRID:
    gap = a * H / 2
    K = ratio * (1 - a) / a
    mass = RHO_F / ratio * (H - 2 * gap) * LB
    tag = f"a{a:g}_r{ratio:.4g}"
    u = out / f"gap_{tag}.urdf"
    urdf(u, gap, mass)
    base = [f'body.urdf="{u}"', f"time.end={STEPS * 0.001:.6g}", "output.progress_every=1000"] + extra
    # 1. K_eff from one dF/ds̈ step.
    o = out / f"gap_{tag}_derivative"
    run(CASE, o, base + ["time.end=0.001", 'coupling.mode="derivative"', "coupling.relative_drop=1e-8"])
    D = float(rows(o / "coupling.csv")[0]["dF_dsddot [kg/m]"])
    K_eff = -D / mass
    row = dict(a=a, density_ratio=ratio, K=K, K_eff=K_eff, mass=mass)
    # 2. Monolithic spurious-mode growth per scheme.
    for name, al, be, ga in SCHEMES:
        o = out / f"gap_{tag}_{name.replace(' ', '_')}"
        code, err = run(CASE, o, base + ['body.integrator="family"', f"body.alpha={al}", f"body.beta={be}",
                                         f"body.gamma={ga}"], check=False)
        acc = accelerations(o)
        row[f"{name}: measured"] = growth(acc) if code == 0 else float("nan")
        row[f"{name}: max |Δ²s̈|/s̈"] = spurious_content(acc) if code == 0 else float("nan")
        row[f"{name}: |λ| at K_eff"] = abs(spurious(al, be, ga, K_eff)[0])
        row[f"{name}: |λ| at K"] = abs(spurious(al, be, ga, K)[0])
        row[f"{name}: bounded"] = code == 0 and max(abs(v) for v in acc) < 100 * abs(acc[0])
    # 3. Explicit partitioned at two Δt.
    for dt in (0.001, 0.0001):
        o = out / f"gap_{tag}_explicit_dt{dt:g}"
        code, err = run(CASE, o, [f'body.urdf="{u}"', f"time.dt={dt}", f"time.end={STEPS * dt:.6g}",
                                  "time.max_step_cuts=0", 'body.integrator="explicit"', 'coupling.mode="explicit"',
                                  "output.progress_every=1000"] + extra, check=False)
        acc = accelerations(o)
        amp = max(abs(v) for v in acc[-3:]) / max(abs(acc[0]), 1e-30) if acc else float("nan")
        row[f"explicit dt={dt:g}: s̈ amplification over {STEPS} steps"] = amp if code == 0 else float("inf")
    # 4. Relaxed subiterations just below and above the critical ω predicted from K_eff (α = 1),
    #    and at 0.95 × the one predicted from the geometric K.
    for label, omega in (("0.9 ω_c(K_eff)", 0.9 * 2 / (1 + K_eff)), ("1.1 ω_c(K_eff)", 1.1 * 2 / (1 + K_eff)),
                         ("0.95 ω_c(K)", 0.95 * 2 / (1 + K))):
        omega = min(omega, 1.0)  # the relaxation factor is at most 1
        o = out / f"gap_{tag}_relaxed_{label.split()[0]}_{'Keff' if 'K_eff' in label else 'K'}"
        code, err = run(CASE, o, base + ["time.end=0.001", "time.max_step_cuts=0", 'coupling.mode="relaxed"',
                                         f"coupling.omega={omega}", "coupling.relative_drop=1e-6",
                                         "coupling.max_subiterations=300"], check=False)
        r = [float(x["residual [N/m]"]) for x in rows(o / "coupling.csv")]
        rho = r[2] / r[1] if len(r) > 2 and r[1] != 0 else float("nan")
        row[f"relaxed {label}: omega"] = omega
        row[f"relaxed {label}: ratio"] = rho
        row[f"relaxed {label}: converged"] = code == 0
    row["omega_c(K_eff)"] = 2 / (1 + K_eff)
    row["omega_c(K)"] = 2 / (1 + K)
    table.append(row)
    print(f"gap_study: a = {a}, rho_f/rho_s = {ratio:.4g}: K = {K:.3g}, K_eff = {K_eff:.3g}", flush=True)

with open(out / "gap_study.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
    w.writeheader()
    w.writerows(table)

L = ["# The finite-element gap case: spurious modes, explicit coupling, relaxation", "",
     f"cases/gap_block.toml: channel H = {H * 1e3:g} mm, block {LB * 1e3:g} mm long, ρ_f = {RHO_F:g}; "
     "Δt = 1 ms, backward-Euler fluid; K = (ρ_f/ρ_s)(1 − a)/a (eq. VII.14), K_eff = −(dF/ds̈)/m measured.", "",
     "| a | ρ_f/ρ_s | K (eq. VII.14) | K_eff (measured) | K_eff/K |", "|---|---|---|---|---|"]
for r in table:
    L.append(f"| {r['a']:g} | {r['density_ratio']:.4g} | {r['K']:.4g} | {r['K_eff']:.4g} | {r['K_eff'] / r['K']:.3f} |")
L += ["", "Spurious-mode growth factor per step, monolithic (measured | eq. VII.17 at K_eff (error) | at K). "
      "Backward Euler (λ = 0) shows no mode at all: its max |Δ²s̈|/s̈ is given instead (the physical drift; "
      "the Newmark schemes: O(1)).", "",
      "| K | " + " | ".join(s[0] for s in SCHEMES) + " |", "|---|" + "---|" * len(SCHEMES)]
for r in table:
    cells = []
    for name, *_ in SCHEMES:
        m, pe, pk = r[f"{name}: measured"], r[f"{name}: |λ| at K_eff"], r[f"{name}: |λ| at K"]
        if pe < 1e-6:  # backward Euler: λ = 0 (the formula gives round-off)
            cells.append(f"none: max \\|Δ²s̈\\|/s̈ = {r[f'{name}: max |Δ²s̈|/s̈']:.1e} \\| 0 \\| 0")
            continue
        cells.append(f"{m:.4f} \\| {pe:.4f} ({(m - pe) / pe * 100:+.1f} %) \\| {pk:.4f}")
    L.append(f"| {r['K']:.4g} | " + " | ".join(cells) + " |")
L += ["", f"Explicit partitioned mode (α = β = γ = 0, stable iff K < 1): |s̈| of the last steps / |s̈₁| after {STEPS} steps; "
      "monolithic backward Euler bounded at every K:", "", "| K | Δt = 1 ms | Δt = 0.1 ms | monolithic BE bounded |", "|---|---|---|---|"]
for r in table:
    L.append(f"| {r['K']:.4g} | {r[f'explicit dt=0.001: s̈ amplification over {STEPS} steps']:.3g} | "
             f"{r[f'explicit dt=0.0001: s̈ amplification over {STEPS} steps']:.3g} | {r['backward Euler: bounded']} |")
L += ["", "Relaxed subiterations (backward Euler, α = 1), one step: converged (residual ratio per subiteration; "
      "affine prediction 1 − ω(1 + K_eff)):", "",
      "| K | ω_c = 2/(1 + K_eff) | 2/(1 + K) | at 0.9 ω_c(K_eff) | at 1.1 ω_c(K_eff) | at 0.95 × 2/(1 + K) |",
      "|---|---|---|---|---|---|"]
for r in table:
    cells = []
    for label in ("0.9 ω_c(K_eff)", "1.1 ω_c(K_eff)", "0.95 ω_c(K)"):
        ok = "converges" if r[f"relaxed {label}: converged"] else "diverges"
        cells.append(f"{ok} ({r[f'relaxed {label}: ratio']:.3f})")
    L.append(f"| {r['K']:.4g} | {r['omega_c(K_eff)']:.4g} | {r['omega_c(K)']:.4g} | " + " | ".join(cells) + " |")
(out / "gap_study.md").write_text("\n".join(L) + "\n")
print("\n".join(L))
