#!/usr/bin/env bash
# Installs, with apt, exactly what Meniscus needs to build, test and plot; does nothing when all is present.
# Usage: bash cmake/install-deps.sh        (as root, or with sudo available)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # toolchain
  libeigen3-dev                                  # small dense tensors, sparse matrices
  libopenmpi-dev openmpi-bin                     # MPI
  libmetis-dev                                   # graph partitioning
  libhdf5-openmpi-dev                            # parallel HDF5 output
  libgmsh-dev gmsh                               # mesh reading / on-the-fly meshing
  libgsl-dev                                     # root finding, erf (reference solutions)
  libsuitesparse-dev                             # CHOLMOD, UMFPACK: the implicit mode's sparse direct solvers
  libgtest-dev libgmock-dev                      # unit tests
  libbenchmark-dev                               # micro-benchmarks
  libtomlplusplus-dev                            # TOML decks with line/column errors
  libcli11-dev                                   # command-line parsing
  libfmt-dev                                     # formatting
  python3 python3-numpy python3-matplotlib python3-h5py   # plotting and study scripts
  python3-meshio                                 # the test that meshio reads every field of results.xdmf
)
# Optional, not installed here: python3-paraview (about 540 MB with its libraries). Where pvpython exists, ctest
# also checks that ParaView's XDMF readers read every field (cli_viewers_paraview).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
