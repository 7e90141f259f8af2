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
# The installed tool runs its STEP verbs through the installed helper
# (libexec/cadseg/cadseg-occt): a B-rep of the demo part, meshed back.
if [ -x "$BUILD/cadseg-occt" ]; then
  "$TMP/prefix/bin/cadseg" demo --out "$TMP/demo" > /dev/null
  "$TMP/prefix/bin/cadseg" brep "$TMP/demo/filleted_block.stl" -o "$TMP/demo/b" --quiet
  "$TMP/prefix/bin/cadseg" tessellate "$TMP/demo/b.step" -o "$TMP/demo/t" --quiet
  test -s "$TMP/demo/t.gt.txt"
  echo "consumer-test: the installed cadseg ran brep and tessellate through its cadseg-occt helper"
fi
