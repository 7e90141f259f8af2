#!/usr/bin/env bash
# Segments every mesh of the shared data (labelled and unlabelled) with
# default parameters into OUTDIR (NAME.pred.txt, NAME.ply per mesh), or, with
# --compare A B, counts the meshes whose pred.txt and PLY are byte-identical
# in two such folders. For "output unchanged" claims: run it before and after
# a change and compare.
# usage: bench/regress.sh BUILD_DIR OUTDIR   |   bench/regress.sh --compare A B
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
if [ "${1:-}" = "--compare" ]; then
  a=$2 b=$3 same=0 diff=0
  for p in "$a"/*.pred.txt; do
    n=$(basename "$p" .pred.txt)
    if cmp -s "$p" "$b/$n.pred.txt" && cmp -s "$a/$n.ply" "$b/$n.ply"; then same=$((same + 1))
    else diff=$((diff + 1)); echo "differs: $n"; fi
  done
  echo "byte-identical: $same, different: $diff"
  [ "$diff" -eq 0 ]
  exit
fi
BUILD=$1 OUTDIR=$2
mkdir -p "$OUTDIR"
# Two at a time: the machine has two cores.
find "$DATA"/real "$DATA"/synth "$DATA"/genuine "$DATA"/stl -iname '*.stl' | sort |
  xargs -P "${JOBS:-2}" -I{} sh -c 'n=$(basename "$1"); n=${n%.*}; d=$(basename "$(dirname "$1")");
    "$2/cadseg" segment "$1" -o "$3/$d.$n" --quiet 2>"$3/$d.$n.err" || echo "failed: $d/$n"' _ {} "$BUILD" "$OUTDIR"
echo "segmented $(ls "$OUTDIR"/*.pred.txt | wc -l) meshes into $OUTDIR"
