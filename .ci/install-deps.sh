#!/usr/bin/env bash
# Installs every Debian 12 package clogsim needs to build, test and render.
# Idempotent: does nothing when all of them are already installed.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config   # toolchain (g++ 12, C++20, OpenMP)
  python3                                # .ci/check-layers, pipelines' scripts
  libeigen3-dev                          # small dense linear algebra (profile fits)
  libcli11-dev                           # command line
  libtomlplusplus-dev                    # TOML config files
  librandom123-dev                       # counter-based random numbers (Philox)
  catch2                                 # tests (Catch2 v2)
  libhdf5-dev                            # checkpoints (the one-process build's serial HDF5)
  libhdf5-openmpi-dev                    # checkpoints of MPI runs: parallel HDF5, every rank writes its part
  libxxhash-dev                          # checkpoint checksums (XXH3)
  paraview-dev python3-paraview          # VTK 9.2 (ParaView 5.11) and pvpython
  libosmesa6-dev                         # off-screen OpenGL without X
  libpng-dev zlib1g-dev                  # reading PNG files (render/PngFile.cpp)
  ffmpeg                                 # movies
  lammps openmpi-bin                     # the reference benchmark (fix srd)
  libopenmpi-dev                         # MPI headers: ParaView's VTK (charts) looks for MPI at configure time
  xvfb xauth                             # pvbatch screenshots (ParaView is X-only)
  chromium                               # the study report's page test (headless, no network)
  python3-dev                            # Python headers and libpython: ParaView's Catalyst (src/catalyst) needs them
  paraview libqt5svg5                    # the ParaView GUI for Catalyst Live (libqt5svg5: its toolbar icons)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
