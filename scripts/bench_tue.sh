#!/usr/bin/env bash
# One cardiac cycle of cases/tue_validation.toml (T_p = 2.45 s, 1000 steps of 2.45 ms) on the
# finest mesh of the convergence study (mesh.size_scale = 1.0), with the case's modified
# Newton (newton.reuse_factorization = true) and with full Newton (a fresh Jacobian every
# iteration); prints wall time, unknowns, Newton iterations and factorizations per step, and
# peak memory. Each run goes through /usr/bin/time -v.
#
#   scripts/bench_tue.sh [--scale S] [--out DIR] [--modes reuse,full]
#
# Default DIR /tmp/bench_tue (run folders and bench.md). Run nothing else heavy meanwhile:
# the runs are one after the other, one core each.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exe=${VALVEFSI:-$repo/build/apps/valvefsi}
scale=1.0 out=/tmp/bench_tue modes=reuse,full
while [[ $# -gt 0 ]]; do
  case $1 in
    --scale) scale=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --modes) modes=$2; shift 2 ;;
    -h|--help) sed -n 2,12p "$0"; exit 0 ;;
    *) echo "bench_tue: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $exe ]] || { echo "bench_tue: $exe not found (cmake --build $repo/build --target valvefsi)" >&2; exit 1; }
mkdir -p "$out"
echo "== bench_tue $(date -Is), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), mesh.size_scale = $scale"
num() { grep -o "\"$2\": [-0-9.e+]*" "$1/summary.json" | head -1 | awk '{print $2}'; }
{
  echo "| Newton | unknowns | steps | wall [s] | wall per step [s] | Newton its per step | worst | factorizations per step | remeshes | peak memory [MB] |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} > "$out/bench.md"
for mode in ${modes//,/ }; do
  case $mode in reuse) reuse=true ;; full) reuse=false ;; *) echo "bench_tue: mode $mode?" >&2; exit 2 ;; esac
  dir=$out/$mode
  rm -rf "$dir"
  echo "[$(date +%T)] $mode: valvefsi run cases/tue_validation.toml (one cycle, newton.reuse_factorization = $reuse)"
  /usr/bin/time -v "$exe" run "$repo/cases/tue_validation.toml" --out "$dir" -q --set time.end=2.45 \
    --set mesh.size_scale="$scale" --set newton.reuse_factorization=$reuse --set output.fields_every=0 \
    > "$out/$mode.log" 2>&1 || { echo "bench_tue: $mode failed, see $out/$mode.log" >&2; exit 1; }
  steps=$(num "$dir" steps) wall=$(num "$dir" wall_seconds) its=$(num "$dir" newton_iterations)
  fac=$(num "$dir" factorizations) worst=$(num "$dir" worst_newton_iterations) dofs=$(num "$dir" dofs)
  rem=$(num "$dir" remeshes)
  mem=$(awk '/Maximum resident/{printf "%.0f", $6/1024}' "$out/$mode.log")
  awk -v m="$mode" -v d="$dofs" -v s="$steps" -v w="$wall" -v i="$its" -v f="$fac" -v x="$worst" -v r="$rem" -v mb="$mem" \
    'BEGIN{printf "| %s | %d | %d | %.0f | %.3f | %.2f | %d | %.2f | %d | %s |\n", m, d, s, w, w/s, i/s, x, f/s, r, mb}' >> "$out/bench.md"
done
echo
cat "$out/bench.md"
