#!/usr/bin/env bash
# Builds cadseg (Release) and runs the whole test suite. This is the
# README's test command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/browser-deps.sh  # tests/browser's npm packages, from the lockfile
# The browser test (ctest label `browser`) fails here, not skips, when it cannot run.
export CADSEG_REQUIRE_BROWSER=1
BUILD=${BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CADSEG_CMAKE_ARGS:-}
cmake --build "$BUILD" -j"$(nproc)"
ctest --test-dir "$BUILD" --output-on-failure -j"$(nproc)"
# The installed library from another CMake project (examples/consumer).
bash scripts/consumer-test.sh "$BUILD"
# The Python module installed into a venv as the README says, and its suite.
bash scripts/python-install-test.sh "$BUILD"
