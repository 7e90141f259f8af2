#!/usr/bin/env bash
# The Python module as a user installs it (issue 18's acceptance): a venv of
# Debian's own python3 with its system packages, `pip install --no-index
# --no-build-isolation ./python` reusing the build in BUILD (no second
# compile), then the README's one-liner on the demo part and the pytest
# suite against the installed package. Called by scripts/test.sh; does
# nothing when BUILD has no Python module (CADSEG_PYTHON=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=$(cd "${1:-${BUILD_DIR:-build}}" && pwd)
if ! grep -q '^CADSEG_PYTHON:BOOL=ON' "$BUILD/CMakeCache.txt"; then
  echo "python-install-test: $BUILD has no Python module (CADSEG_PYTHON=OFF); skipped"
  exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$TMP/V"
CADSEG_CMAKE_BUILD_DIR="$BUILD" "$TMP/V/bin/pip" install -q --no-index --no-build-isolation ./python \
  > "$TMP/pip.log" 2>&1 || { cat "$TMP/pip.log"; exit 1; }
"$BUILD/cadseg" demo --out "$TMP/demo" > /dev/null
(cd "$TMP" && V/bin/python -c "import cadseg; print(cadseg.segment_file('demo/filleted_block.stl').regions[:3])") \
  | tee "$TMP/regions.txt"
grep -q "Region(id=0" "$TMP/regions.txt"
# The suite against the installed package (not the build tree).
(cd "$TMP" && CADSEG_BINARY="$BUILD/cadseg" CADSEG_SHARED_DIR="${CADSEG_SHARED_DIR:-$OLDPWD/../shared}" \
  PYTHONDONTWRITEBYTECODE=1 V/bin/python -m pytest -q -p no:cacheprovider "$OLDPWD/python/tests")
echo "python-install-test: the venv install works and its pytest suite passes"
