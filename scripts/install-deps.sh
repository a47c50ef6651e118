#!/usr/bin/env bash
# Installs the Debian 12 packages ValveFSI builds and runs with. Idempotent: when every
# package is already present it only checks (dpkg-query) and returns in well under a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config libgtest-dev
  libeigen3-dev            # Eigen 3.4
  libsuitesparse-dev       # UMFPACK 5.12
  libopenblas0-serial      # optimized BLAS: UMFPACK is 2-3x slower on the reference BLAS
  coinor-libipopt-dev      # Ipopt (TNLP interface)
  liburdfdom-dev           # URDF parser
  libgmsh-dev gmsh         # Gmsh C++ API
  libtomlplusplus-dev      # TOML case files
  libcli11-dev             # command line
  python3-matplotlib python3-numpy   # plots, through /usr/bin/python3
  python3-jsonschema       # tests/schema/check_cases.py: the case files against their JSON Schema
  python3-vtk9             # tests/vtk: the VTU/PVD output read by VTK's own readers
  snakemake                # valvefsi study --snakefile: studies on a workstation or a cluster
  libpetsc-real-dev        # PETSc with MUMPS, hypre, OpenMPI: fem/petsc_solver, valvefsi-mpi (optional to the build)
  openmpi-bin              # mpirun: valvefsi-mpi and its test (tests/mpi)
  clang-14 libclang-rt-14-dev llvm-14  # fuzzing (scripts/fuzz.sh): libFuzzer, ASan/UBSan, llvm-symbolizer, llvm-cov
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
