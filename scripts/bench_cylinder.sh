#!/usr/bin/env bash
# Schäfer–Turek cylinder benchmark: valvefsi vs the FEniCSx peer (/work/shared/data/peers.md)
# on the peer's own meshes (/work/shared/data/peer-meshes).
#
#   scripts/bench_cylinder.sh [--steps N] [--out DIR] [--repeat R] [--skip-2d1] [--skip-2d3] [--no-peer] [--report-only]
#                             [--meshes-2d3 0.029,0.018,0.0128] [--meshes-2d1 0.029,...,0.009]
#
#   2D-3 (BDF2, dt = 0.01, N steps, default 800 = t in [0, 8]) on cyl_h0.029 / h0.018 / h0.0128
#   (19 589 / 49 528 / 97 128 unknowns), each with full Newton (newton.reuse_factorization =
#   false, as the peer) and with reuse (true), ValveFSI on one thread, the FEniCSx peer
#   (../shared/peers/dolfinx_cylinder.py) on the other core in the same run (it needs
#   `apt-get install -y python3-dolfinx python3-gmsh`, for this benchmark only; --no-peer
#   without it); 2D-1 (steady) on the four peer meshes.
#   Case files: validation/schaefer_turek/cylinder_2d{3,1}_peer_mesh.toml (straight cells).
#   Every run goes through /usr/bin/time -v (peak memory). Run folders: DIR (default
#   /tmp/bench_cylinder), table also in DIR/bench.md. Run nothing else heavy meanwhile.
# Environment: VALVEFSI (default build/apps/valvefsi), PYTHON (default /usr/bin/python3).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exe=${VALVEFSI:-$repo/build/apps/valvefsi}
py=${PYTHON:-/usr/bin/python3}
[[ -x $exe ]] || { echo "bench: $exe not found (cmake --build $repo/build --target valvefsi)" >&2; exit 1; }

echo "== bench_cylinder $(date -Is) on $(hostname), $(nproc) cores"
echo "valvefsi: $exe"
umf=$(ldd "$exe" | awk '/libumfpack/{print $3}')
echo "libumfpack: ${umf:-not linked}"
if [[ -n $umf ]]; then
  ldd "$umf" | grep -E 'blas|lapack|openblas|mkl|blis' | sed 's/^/  /'
  blas=$(ldd "$umf" | awk '/libblas\.so/{print $3}')
  [[ -n $blas ]] && echo "  libblas.so.3 -> $(readlink -f "$blas")"
fi
lapack=$(ldd "$exe" | awk '/liblapack\.so/{print $3}')
[[ -n $lapack ]] && echo "  liblapack.so.3 -> $(readlink -f "$lapack")"
echo "OPENBLAS_* / OMP_NUM_THREADS environment:"
env | grep -E '^(OPENBLAS_[A-Z_]*|OMP_NUM_THREADS)=' | sed 's/^/  /' || echo "  (none)"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
VALVEFSI=$exe exec "$py" "$repo/scripts/bench_cylinder.py" --exe "$exe" "$@"
