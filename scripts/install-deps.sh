#!/usr/bin/env bash
# Installs every build and test dependency of cadseg from Debian's packages.
# Safe to run more than once; needs root (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PKGS=(
  build-essential cmake ninja-build pkg-config git python3
  libeigen3-dev          # least-squares fits, small dense linear algebra
  libnanoflann-dev       # k-d tree for mean-shift neighbourhoods (paper 5.2)
  libcli11-dev           # command-line parsing
  nlohmann-json3-dev     # JSON reports and parameter files
  libfmt-dev             # formatting of reports and messages
  libtbb-dev             # deterministic parallel loops
  libcpp-httplib-dev     # the `cadseg view` local web server
  libtinyobjloader-dev   # OBJ reader
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev       # benchmarks
  libocct-data-exchange-dev libocct-modeling-algorithms-dev
  libocct-modeling-data-dev libocct-foundation-dev   # STEP -> mesh + ground truth
  libocct-ocaf-dev       # cadseg brep: the STEP's face names and colours (XCAF documents: TKLCAF)
  clang libclang-rt-14-dev  # libFuzzer and sanitizers
  pybind11-dev python3-dev   # the Python module cadseg (python/, CMake option CADSEG_PYTHON)
  python3-numpy              # its arrays (segment(vertices, faces), results)
  python3-pytest             # its test suite (ctest Python.pytest)
  python3-distributed        # python -m cadseg.batch over a Dask cluster, and its LocalCluster test
  python3-venv python3-setuptools python3-wheel python3-pybind11  # offline venv install: pip install ./python
  python3-gmsh python3-meshio  # tests/io/read_exports.py: independent readers of the --format outputs
  chromium nodejs        # `cadseg view`'s browser tests (tests/browser: playwright-core drives chromium)
)
# npm for the browser tests' `npm ci` (scripts/browser-deps.sh): Debian's,
# unless one is on PATH already (NodeSource's nodejs bundles npm and
# conflicts with Debian's package).
command -v npm > /dev/null || PKGS+=(npm)
if [ -n "${CADSEG_SKIP_APT:-}" ]; then exit 0; fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then echo "install-deps: all packages present"; exit 0; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
