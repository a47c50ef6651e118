#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   bash scripts/setup.sh main   install what is missing, build, run the main job
#   bash scripts/setup.sh test   install what is missing, build, run the whole test suite,
#                                then fuzz the input readers for 45 s each
# The build goes to build/ (Release); the main job writes out/tue/.
set -euo pipefail
mode="${1:-main}"
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "setup: built build/apps/valvefsi (log: build.log)"

case "$mode" in
  main)
    # The main job: the TU/e rigid-leaflet validation (REFERENCE.md §3), the shipped case's three
    # cardiac cycles with adaptive BDF2 steps (time.tolerance = 1e-3: about 100 s on 2 cores
    # instead of the fixed 2.45 ms steps' 230 s; theta_max within 0.03 deg of them), beside the
    # TU/e CCD experiment and the thesis. Writes out/tue/report.md, out/tue/angle.png and the
    # run's standard figures (out/tue/tue_validation/figures/).
    ./build/apps/valvefsi run cases/tue_validation.toml --out out/tue/tue_validation \
      --set time.adaptive=true --set time.tolerance=1e-3 --set output.figures=true
    /usr/bin/python3 validation/tue/report.py out/tue
    ;;
  test)
    (cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900)
    # The readers of outside input fuzzed for 45 s each (FUZZ_SECONDS), as many at once as there
    # are cores; anything a harness finds fails the test command (scripts/fuzz.sh, build-fuzz/).
    # 45 s rather than 60 keeps .ci/run within 15 min on two cores: the clang build of the
    # harnesses and the runs took 5.1 min with 60 s.
    FUZZ_SECONDS="${FUZZ_SECONDS:-45}" bash scripts/fuzz.sh
    ;;
  *)
    echo "usage: bash scripts/setup.sh main|test" >&2
    exit 2
    ;;
esac
