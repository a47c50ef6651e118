#!/usr/bin/python3
"""Tables VII.1–VII.2 of the thesis (REFERENCE.md §2.2): the explicit scheme on the chapter VII
valve (blood, I = 3.909e-6, backward-Euler fluid, one fluid solve per step) at Δt = 1 ms and
0.01 ms, beside the thesis's values, with the growth per step and its (in)dependence on Δt.

The thesis labels the tables α = β = γ = 0, but its own θ and θ̇ columns obey
θⁿ⁺¹ = θⁿ + Δt θ̇ⁿ + Δt²/2 θ̈ⁿ (e.g. 0.3841 → 0.3819 → 0.4255 with θ̇ = 0.28, −4.69, 91.84), i.e.
γ = 1/2. Both are run. The growth is compared with the 1D gap model's spurious roots
(eq. VII.17 with α = β = 0) at K_eff = −(dM/dθ̈)/I, dM/dθ̈ measured by one dM/dθ̈ step.

    /usr/bin/python3 validation/coupling/table_vii12.py [OUT] [--set KEY=VALUE ...]

Writes OUT/table_vii12.md (default OUT: validation/coupling/out). About 20 s.
"""
import cmath
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CH7_BLOOD, parse_args, rows, run  # noqa: E402

out, extra = parse_args("table_vii12.py [OUT] [--set KEY=VALUE ...]")
I = 3.909e-6
URDF = 'body.urdf="urdf/ch7_leaflet_I3.909e-6.urdf"'
THESIS = {0.001: [284.91, -4971.54, 96525.94, -5054412.89], 1e-5: [269.71, -4319.77, 71972.37, -1193827.07]}


def spurious(alpha, beta, gamma, K):
    """λ₂,₃ of eq. VII.17."""
    d = cmath.sqrt((alpha + beta + gamma) ** 2 * K * K - 4 * K * (1 + alpha * K - beta - gamma))
    return [((alpha - beta - gamma) * K + s * d) / (2 * (1 + alpha * K)) for s in (1, -1)]


# dM/dθ̈ at the first step (the leaflet at rest, closed), by the thesis's own finite difference.
d_run = out / "explicit_dMdthetaddot"
run(CH7_BLOOD, d_run, ["time.dt=0.001", "time.end=0.001", URDF, 'coupling.mode="derivative"'] + extra)
D = float(rows(d_run / "coupling.csv")[0]["dM_dthetaddot [kg m2/m]"])
K = -D / I

lines = ["# Tables VII.1–VII.2: the explicit scheme, blood, I = 3.909e-6 kg m²/m", "",
         f"Measured dM/dθ̈ = {D:.4g} kg m²/m at the first step, so K_eff = −(dM/dθ̈)/I = {K:.1f}.", ""]
for gamma in (0.5, 0.0):
    lam = max(spurious(0, 0, gamma, K), key=abs)
    lines += [f"## α = β = 0, γ = {gamma}" + (" (what the thesis's θ, θ̇ columns obey)" if gamma else " (the tables' label)"),
              "", f"1D model at K_eff: dominant spurious root λ = {lam.real:.2f}{lam.imag:+.2f}i, |λ| = {abs(lam):.2f}"
              + (" (a complex pair: the growth shows over two steps, λ² ≈ −K)" if abs(lam.imag) > 1e-9 else ""), "",
              "| Δt | step | t [s] | θ [rad] | θ̇ [rad/s] | θ̈ [rad/s²] | thesis θ̈ | ratio θ̈ₙ/θ̈ₙ₋₁ |", "|---|---|---|---|---|---|---|---|"]
    for dt in (0.001, 1e-5):
        o = out / f"explicit_gamma{gamma}_dt{dt:g}"
        code, err = run(CH7_BLOOD, o, [f"time.dt={dt}", f"time.end={4 * dt:.10g}", "time.max_step_cuts=0", URDF,
                                       'body.integrator="family"', "body.alpha=0", "body.beta=0", f"body.gamma={gamma}",
                                       'coupling.mode="explicit"', "newton.max_iterations=40"] + extra, check=False)
        h = rows(o / "history.csv")
        prev = None
        for k, r in enumerate(h):
            a = float(r["theta_ddot [rad/s2]"])
            ratio = f"{a / prev:.2f}" if prev else ""
            lines.append(f"| {dt:g} | {k + 1} | {float(r['time [s]']):.5f} | {float(r['theta [rad]']):.4f} | "
                         f"{float(r['theta_dot [rad/s]']):.3f} | {a:.5g} | {THESIS[dt][k]:.5g} | {ratio} |")
            prev = a
        if code != 0:
            lines.append(f"| {dt:g} | {len(h) + 1} | | | | failed ({err.split('partitioned coupling: ')[-1][:110]}) | {THESIS[dt][len(h)]:.5g} | |")
    lines.append("")
(out / "table_vii12.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
