#!/usr/bin/env bash
# Schäfer–Turek (1996) cylinder benchmarks 2D-1, 2D-2, 2D-3 with the shipped case files,
# then compare.py (table, report.md, plots). See validation/README.md.
#
#   run.sh [OPTIONS] [OUTDIR]          default OUTDIR: validation/schaefer_turek/out
#     --only LIST        comma list of 2d1,2d2,2d3,2d3_fine (default: all four)
#     --mesh-study       instead: 2D-1 on four mesh sizes (OUTDIR/mesh_study/)
#     --set KEY=VALUE    passed to every transient run (e.g. --set time.end=0.3 for a smoke
#                        test); repeatable
# Environment: VALVEFSI (default: <repo>/build/apps/valvefsi), PYTHON (default /usr/bin/python3).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
exe=${VALVEFSI:-$repo/build/apps/valvefsi}
py=${PYTHON:-/usr/bin/python3}
cases=$repo/cases
out=""
only="2d1,2d2,2d3,2d3_fine"
mesh_study=0
sets=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --only) only=$2; shift 2 ;;
    --mesh-study) mesh_study=1; shift ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n 2,11p "$0"; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) out=$1; shift ;;
  esac
done
out=${out:-$here/out}
[[ -x $exe ]] || { echo "run.sh: $exe not found (build: cmake --build $repo/build --target valvefsi)" >&2; exit 1; }
mkdir -p "$out"

# run NAME CASEFILE [ARGS...]: one case into $out/NAME, log in $out/NAME.log
run() {
  local name=$1 file=$2; shift 2
  echo "[$(date +%T)] $name: $exe run $file -o $out/$name $*"
  if /usr/bin/time -v "$exe" run "$file" -o "$out/$name" "$@" >"$out/$name.log" 2>&1; then
    echo "[$(date +%T)] $name: done ($(grep -o '"wall_seconds": [0-9.]*' "$out/$name/summary.json" | cut -d' ' -f2) s)"
  else
    echo "[$(date +%T)] $name: FAILED, see $out/$name.log" >&2; tail -5 "$out/$name.log" >&2; return 1
  fi
}

status=0
if [[ $mesh_study == 1 ]]; then
  # 2D-1 with all three element sizes of the shipped mesh (h_far 0.025, h_cylinder 0.0015,
  # h_wake 0.012) scaled by one factor.
  mkdir -p "$out/mesh_study"
  for f in 2.0 1.4 1.0 0.7; do
    hf=$(awk -v f=$f 'BEGIN{printf "%.6g", 0.025*f}')
    hc=$(awk -v f=$f 'BEGIN{printf "%.6g", 0.0015*f}')
    hw=$(awk -v f=$f 'BEGIN{printf "%.6g", 0.012*f}')
    run "mesh_study/scale_$f" "$cases/cylinder_2d1.toml" -q \
      --set mesh.channel_cylinder.h_far=$hf --set mesh.channel_cylinder.h_cylinder=$hc \
      --set mesh.channel_cylinder.h_wake=$hw || status=1
  done
  "$py" "$here/compare.py" --mesh-study "$out/mesh_study" || status=1
  exit $status
fi

IFS=, read -ra want <<<"$only"
for c in "${want[@]}"; do
  case $c in
    2d1) run 2d1 "$cases/cylinder_2d1.toml" -q || status=1 ;;
    2d2) run 2d2 "$cases/cylinder_2d2.toml" -q "${sets[@]}" || status=1 ;;
    2d3) run 2d3_dt0.005 "$cases/cylinder_2d3.toml" -q "${sets[@]}" || status=1 ;;
    2d3_fine) run 2d3_dt0.0025 "$cases/cylinder_2d3.toml" -q --set time.dt=0.0025 "${sets[@]}" || status=1 ;;
    *) echo "run.sh: unknown case $c" >&2; exit 2 ;;
  esac
done
"$py" "$here/compare.py" "$out" || status=1
exit $status
