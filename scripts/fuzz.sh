#!/usr/bin/env bash
# Fuzzing the four readers of outside input with libFuzzer (issue 18; harnesses in tests/fuzz/):
#   bash scripts/fuzz.sh            build build-fuzz/, fuzz each harness for FUZZ_SECONDS (60) s:
#                                   the part of `bash scripts/setup.sh test` that CI runs
#   bash scripts/fuzz.sh 1000000    a longer campaign: 10^6 executions per harness, going on past
#                                   findings (libFuzzer's fork mode); with FUZZ_SECONDS set as
#                                   well, each harness stops at whichever comes first
#   bash scripts/fuzz.sh coverage   line coverage of each reader's sources on the seeds and the
#                                   corpus the runs grew (build-fuzz-cov/, clang's llvm-cov)
# Prints, per harness: executions, findings, libFuzzer's coverage counters (cov: edges, ft:
# features) and the corpus size; exits 1 if any harness found anything. Each harness starts from
# its seeds (tests/fuzz/corpus/NAME, only read) and grows build-fuzz/corpus/NAME; a finding's
# input is saved as build-fuzz/findings/NAME/{crash,leak,timeout,oom}-SHA1, and
#   build-fuzz/fuzz_NAME build-fuzz/findings/NAME/crash-...
# runs it again with the report. Environment: FUZZ_HARNESSES (default: case urdf msh checkpoint),
# FUZZ_JOBS (harnesses at once, default: the number of cores), FUZZ_SECONDS, FUZZ_TIMEOUT (s per
# input, default 20), FUZZ_RSS_MB (default 2048), CXX_FUZZ (default: clang++-14, else clang++).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"

mode="${1:-time}"
harnesses=(${FUZZ_HARNESSES:-case urdf msh checkpoint})
jobs="${FUZZ_JOBS:-$(nproc)}"
seconds="${FUZZ_SECONDS:-60}"
time_cap="${FUZZ_SECONDS:-}"  # a campaign's time limit, if one is given
timeout="${FUZZ_TIMEOUT:-20}"
rss="${FUZZ_RSS_MB:-2048}"
cxx="${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++ || true)}"
[ -n "$cxx" ] || { echo "fuzz: no clang++ (install the Debian packages clang-14 libclang-rt-14-dev: scripts/install-deps.sh)" >&2; exit 1; }
llvm_bin=/usr/lib/llvm-14/bin
export ASAN_SYMBOLIZER_PATH="$llvm_bin/llvm-symbolizer"
export LSAN_OPTIONS="suppressions=$top/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

build() {  # build DIR [cmake options...]
  local dir="$1"; shift
  local t0=$SECONDS log="$dir/build.log"
  mkdir -p "$dir"
  cmake -S tests/fuzz -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" "$@" > "$log" 2>&1 || { cat "$log"; exit 1; }
  cmake --build "$dir" -j"$(nproc)" >> "$log" 2>&1 || { tail -50 "$log"; exit 1; }
  echo "fuzz: built $dir/fuzz_{$(IFS=,; echo "${harnesses[*]}")} in $((SECONDS - t0)) s (log: $log)"
}

# The case harness's dictionary, from cases/KEYS.md (generated from the key declarations): table
# and key names, the words a key takes, TOML's syntax and the override separator.
case_dict() {
  {
    grep -oE '^#+ \[[a-z_.]+' cases/KEYS.md | sed -E 's/^#+ \[//; s/\.$//' | sort -u | sed 's/.*/"[&]"/'
    grep -oE '^\| `[a-z_0-9]+` \|' cases/KEYS.md | sed -E 's/^\| `(.*)` \|/"\1 = "/' | sort -u
    grep -oE '`"[a-z_0-9]+"`' cases/KEYS.md | tr -d '`' | sort -u | sed 's/"/\\"/g; s/.*/"&"/'
    printf '%s\n' '"[["' '"]]"' '"\"\"\""' "\"'''\"" '"true"' '"false"' '"inf"' '"-nan"' '"1e-300"' '"0x7f"' \
      '"1979-05-27T07:32:00Z"' '"{ a = 1 }"' '"\\u00e9"' '"\x00"' '"\x00time.dt="' '"\x00boundary.inlet.type="'
  } > build-fuzz/case.dict
}

run_harness() {  # run_harness NAME: fuzz it, log in build-fuzz/NAME.log
  local h="$1"
  local corpus="build-fuzz/corpus/$h" findings="build-fuzz/findings/$h"
  mkdir -p "$corpus" "$findings" "build-fuzz/tmp/$h"
  local opts=(-timeout="$timeout" -rss_limit_mb="$rss" -print_final_stats=1 -artifact_prefix="$findings/")
  local dict="tests/fuzz/$h.dict"
  [ "$h" = case ] && dict=build-fuzz/case.dict
  [ -f "$dict" ] && opts+=(-dict="$dict")
  if [ "$mode" = time ]; then
    opts+=(-max_total_time="$seconds")
  else
    opts+=(-runs="$mode" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
    [ -n "$time_cap" ] && opts+=(-max_total_time="$time_cap")
  fi
  local rc=0
  TMPDIR="$top/build-fuzz/tmp/$h" "build-fuzz/fuzz_$h" "${opts[@]}" "$corpus" "tests/fuzz/corpus/$h" \
    > "build-fuzz/$h.log" 2>&1 || rc=$?
  echo "$rc" > "build-fuzz/$h.rc"
}

report() {  # one line per harness; returns 1 if any found something
  local bad=0
  printf '%-11s %12s %9s %9s %7s %7s %s\n' harness executions seconds findings cov ft corpus
  for h in "${harnesses[@]}"; do
    local log="build-fuzz/$h.log" rc
    rc="$(cat "build-fuzz/$h.rc")"
    local last runs secs cov ft found corp
    last="$(grep -E 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)"
    cov="$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<< "$last")"
    ft="$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<< "$last")"
    corp="$(sed -nE 's/.*corp: ([0-9]+(\/[0-9]+[a-zA-Z]*)?).*/\1/p' <<< "$last")"
    runs="$(sed -nE 's/^Done ([0-9]+) runs in ([0-9]+) second.*/\1/p' "$log" | tail -1)"
    secs="$(sed -nE 's/^Done ([0-9]+) runs in ([0-9]+) second.*/\2/p' "$log" | tail -1)"
    if [ -z "$runs" ]; then  # fork mode, or stopped by a finding: the last status line
      runs="$(sed -nE 's/^#([0-9]+).*/\1/p' <<< "$last")"
      secs="$(sed -nE 's/.* time: ([0-9]+)s.*/\1/p' "$log" | tail -1)"
    fi
    found="$(find "build-fuzz/findings/$h" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)"
    printf '%-11s %12s %9s %9s %7s %7s %s\n' "$h" "${runs:-?}" "${secs:-?}" "$found" "${cov:-?}" "${ft:-?}" "${corp:-?}"
    if [ "$rc" != 0 ] || [ "$found" != 0 ]; then
      bad=1
      echo "fuzz: $h: exit code $rc, $found finding(s) in build-fuzz/findings/$h/; the report:" >&2
      grep -E -m1 -A25 '^==[0-9]+==ERROR|^[a-z_]+: unexpected|^fuzz_[a-z]+: |ERROR: libFuzzer' "$log" >&2 || tail -30 "$log" >&2
    fi
  done
  return "$bad"
}

coverage() {
  build build-fuzz-cov -DFUZZ_COVERAGE=ON
  mkdir -p build-fuzz-cov/profiles
  for h in "${harnesses[@]}"; do
    local dirs=("tests/fuzz/corpus/$h")
    [ -d "build-fuzz/corpus/$h" ] && dirs+=("build-fuzz/corpus/$h")
    mkdir -p "build-fuzz-cov/tmp/$h"
    LLVM_PROFILE_FILE="$top/build-fuzz-cov/profiles/$h.profraw" TMPDIR="$top/build-fuzz-cov/tmp/$h" \
      ASAN_OPTIONS=detect_leaks=0 "build-fuzz-cov/fuzz_$h" -runs=0 -timeout="$timeout" "${dirs[@]}" \
      > "build-fuzz-cov/$h.log" 2>&1 || echo "fuzz: $h: an input failed in the coverage run (build-fuzz-cov/$h.log)" >&2
    "$llvm_bin/llvm-profdata" merge -sparse "build-fuzz-cov/profiles/$h.profraw" -o "build-fuzz-cov/profiles/$h.profdata"
    local sources
    case "$h" in
      case) sources=(apps/case/*.cpp apps/case/*.hpp) ;;
      urdf) sources=(physics/rigid_joint.cpp) ;;
      msh) sources=(mesh/msh_reader.cpp mesh/msh_preflight.cpp mesh/gmsh_session.cpp) ;;
      checkpoint) sources=(solver/checkpoint.cpp solver/mesh_section.cpp mesh/mesh_snapshot.cpp mesh/binary_io.hpp) ;;
    esac
    local paths=()
    for s in "${sources[@]}"; do paths+=("$top/$s"); done
    echo "== $h: $(grep -m1 -E 'INITED|DONE' "build-fuzz-cov/$h.log" || echo 'no inputs run')"
    "$llvm_bin/llvm-cov" report "build-fuzz-cov/fuzz_$h" -instr-profile="build-fuzz-cov/profiles/$h.profdata" \
      "${paths[@]}" | sed "s|$top/||"
  done
}

case "$mode" in
  coverage) coverage; exit 0 ;;
  time) ;;
  *[!0-9]*|'') echo "usage: bash scripts/fuzz.sh [RUNS|coverage]" >&2; exit 2 ;;
esac

build build-fuzz
case_dict
rm -rf build-fuzz/findings build-fuzz/tmp
t0=$SECONDS
running=0
for h in "${harnesses[@]}"; do
  run_harness "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait
echo "fuzz: ${harnesses[*]}: $([ "$mode" = time ] && echo "$seconds s each" || echo "$mode executions each"), $jobs at once, $((SECONDS - t0)) s"
report
