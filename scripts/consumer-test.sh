#!/usr/bin/env bash
# Installs the build in BUILD (default: build) to a temporary prefix, then
# configures, builds and runs examples/consumer against it: the check that
# find_package(cadseg COMPONENTS synth) and cadseg::cadseg work from
# another CMake project. Called by scripts/test.sh after ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-${BUILD_DIR:-build}}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cmake --install "$BUILD" --prefix "$TMP/prefix" > "$TMP/install.log"
# A sanitized library needs the sanitizer runtime in the consumer too.
FLAGS=()
if grep -q '^CADSEG_SANITIZE:BOOL=ON' "$BUILD/CMakeCache.txt"; then
  FLAGS=(-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
cmake -S examples/consumer -B "$TMP/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$TMP/prefix" \
  "${FLAGS[@]}" > "$TMP/configure.log" || { cat "$TMP/configure.log"; exit 1; }
cmake --build "$TMP/build" > "$TMP/build.log" || { cat "$TMP/build.log"; exit 1; }
"$TMP/build/consumer"
echo "consumer-test: examples/consumer built and passed against an installed cadseg"
