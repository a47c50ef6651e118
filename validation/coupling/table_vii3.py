#!/usr/bin/python3
"""Table VII.3 of the thesis (REFERENCE.md §2.2): θ̈ at the first three steps (t = 2.45, 4.90,
7.35 ms) of the chapter VII valve (blood, I = 1.9545e-6, Δt = 2.45 ms, backward-Euler fluid)
for each body integrator of the (α, β, γ) family, solved monolithically, beside the thesis's
values (subiterations converged). The pattern is what must match — backward Euler smooth,
second-order Newmark alternating in sign, β = 1/γ = 0 with α = 0.4 growing — not the values.

    /usr/bin/python3 validation/coupling/table_vii3.py [OUT] [--set KEY=VALUE ...]

Writes OUT/table_vii3.md (default OUT: validation/coupling/out). Environment: VALVEFSI.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CH7_BLOOD, parse_args, rows, run  # noqa: E402

out, extra = parse_args("table_vii3.py [OUT] [--set KEY=VALUE ...]")

# (label, alpha, beta, gamma, thesis θ̈1..3)
SCHEMES = [
    ("Newmark α=1/4, β=1/2", 0.25, 0.5, 0.25, (29.201, -26.191, 51.106)),
    ("Newmark α=1/2, β=1", 0.5, 1.0, 0.0, (14.963, 0.413, 14.577)),
    ("Newmark α=0.4, β=0.6", 0.4, 0.6, 0.1, (18.604, 5.101, 1.415)),
    ("β=1, γ=0, α=0.4", 0.4, 1.0, 0.0, (18.604, -8.418, 30.842)),
    ("β=1, γ=0, α=0.5", 0.5, 1.0, 0.0, (14.963, 0.413, 14.577)),
    ("β=1, γ=0, α=0.6", 0.6, 1.0, 0.0, (12.533, 4.354, 9.706)),
    ("β=1, γ=0, α=0.8", 0.8, 1.0, 0.0, (9.449, 7.121, 7.709)),
    ("backward Euler (α=1)", 1.0, 1.0, 0.0, (7.576, 7.587, 7.592)),
    ("β=1, γ=0, α=1.5", 1.5, 1.0, 0.0, (5.077, 6.751, 7.312)),
]

table = []
for label, a, b, g, thesis in SCHEMES:
    sets = ["time.end=0.00735", "body.integrator=family", f"body.alpha={a}", f"body.beta={b}", f"body.gamma={g}"]
    sets += extra
    run(CH7_BLOOD, out / f"alpha{a}_beta{b}_gamma{g}", sets)
    hist = rows(out / f"alpha{a}_beta{b}_gamma{g}" / "history.csv")
    table.append((label, [float(h["theta_ddot [rad/s2]"]) for h in hist[:3]], thesis))

lines = ["# Table VII.3: θ̈ [rad/s²] at the first three steps, blood, I = 1.9545e-6, Δt = 2.45 ms", "",
         "Monolithic (ValveFSI) beside the thesis's partitioned result with converged subiterations.", "",
         "| scheme | ours θ̈₁ | θ̈₂ | θ̈₃ | thesis θ̈₁ | θ̈₂ | θ̈₃ |", "|---|---|---|---|---|---|---|"]
for label, ours, thesis in table:
    lines.append(f"| {label} | " + " | ".join(f"{v:.3f}" for v in ours) + " | " + " | ".join(f"{v:.3f}" for v in thesis) + " |")
(out / "table_vii3.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
