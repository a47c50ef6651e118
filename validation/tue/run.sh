#!/usr/bin/env bash
# TU/e rigid-leaflet validation (REFERENCE.md §3): runs cases/tue_validation.toml (three
# cycles) and the alternative geometric reading cases/tue_validation_long_leaflet.toml,
# then report.py writes angle.png and report.md (our third-cycle peak against the TU/e CCD
# experiment and the thesis's Fluent result, with the discretisation uncertainty of the
# convergence study if one is found).
#
#   validation/tue/run.sh [--study] [OUTDIR]     default OUTDIR: validation/tue/out
#     --study   also run the convergence study validation/tue/study.toml into OUTDIR/study
#               (about 40 min on 2 cores); without it an existing OUTDIR/study is used
# Runs that completed are not repeated; an interrupted one is continued (--restart).
# Environment: VALVEFSI (default: <repo>/build/apps/valvefsi), PYTHON (default /usr/bin/python3).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
exe=${VALVEFSI:-$repo/build/apps/valvefsi}
py=${PYTHON:-/usr/bin/python3}
out="" study=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --study) study=1; shift ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) out=$1; shift ;;
  esac
done
out=${out:-$here/out}
[[ -x $exe ]] || { echo "run.sh: $exe not found (build: cmake --build $repo/build --target valvefsi)" >&2; exit 1; }
mkdir -p "$out"

run() {  # NAME CASEFILE: one case into $out/NAME (log $out/NAME.log), skipped when completed
  local name=$1 file=$2 extra=()
  if grep -qs '"status": "completed"' "$out/$name/summary.json"; then echo "$name: completed earlier"; return 0; fi
  [[ -f $out/$name/checkpoint.bin ]] && extra=(--restart)
  echo "[$(date +%T)] $name: $exe run $file -o $out/$name ${extra[*]:-}"
  "$exe" run "$file" -o "$out/$name" "${extra[@]}" > "$out/$name.log" 2>&1 \
    || { echo "$name: FAILED, see $out/$name.log" >&2; tail -3 "$out/$name.log" >&2; return 1; }
  tail -1 "$out/$name.log"
}

# The two readings in parallel (one core each).
run tue_validation "$repo/cases/tue_validation.toml" & a=$!
run tue_validation_long_leaflet "$repo/cases/tue_validation_long_leaflet.toml" & b=$!
status=0
wait $a || status=1
wait $b || status=1
if [[ $study == 1 ]]; then "$exe" study "$here/study.toml" --out "$out/study" || status=1; fi
"$py" "$here/report.py" "$out" || status=1
exit $status
