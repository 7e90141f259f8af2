#!/usr/bin/env bash
# Issue 18: the labels of every `--format` output (ply, msh via gmsh and
# meshio, 3mf, multi-solid stl) agree with pred.txt on every shared mesh.
# Runs `cadseg batch --format stl,msh,3mf` over the data (or reuses OUTDIR of
# such a run), then tests/io/read_exports.py on each part. Not in CI (CI
# runs a subset: ExportReadback.* in cadseg_tests).
# usage: bench/check-formats.sh [BUILD_DIR] [OUTDIR]
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$HERE/build}
DATA=${CADSEG_DATA:-$HERE/../shared/data}
OUT=${2:-}
PY=/usr/bin/python3  # Debian's, with python3-gmsh and python3-meshio
if [ -z "$OUT" ]; then
  OUT=$(mktemp -d)
  trap 'rm -rf "$OUT"' EXIT
fi
"$BUILD/cadseg" batch "$DATA" -o "$OUT" --format stl,msh,3mf --quiet
ok=0 bad=0
while IFS=$'\t' read -r name mesh status; do
  if [ "$status" != ok ]; then
    echo "$name: batch status $status (skipped)"
    continue
  fi
  if r=$("$PY" "$HERE/tests/io/read_exports.py" "$mesh" "$OUT/$name" 2>&1); then
    ok=$((ok + 1))
  else
    bad=$((bad + 1))
    echo "$name: $r"
  fi
done < <("$PY" -c '
import json, sys
for l in open(sys.argv[1]):
    j = json.loads(l)
    print("%s\t%s\t%s" % (j["part"], j["mesh"], j["status"]))' "$OUT/batch.jsonl")
echo "check-formats: $ok parts agree in every format, $bad disagree"
[ "$bad" -eq 0 ]
