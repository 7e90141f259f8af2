#!/usr/bin/env bash
# The density sweep of issue 15 (outside CI): every shared real part (or
# those of the folders in DENSITY_FOLDERS, e.g. "real synth") re-tessellated
# from its STEP at each relative linear / angular deflection
# L/A (`cadseg tessellate --relative`), segmented with default parameters and
# scored by bench/quality.sh, one "== FOLDER@L/A" section per folder and
# density, in quality.sh's format (bench/compare.py pairs two runs). The
# meshes are made once into OUTDIR/FOLDER@L_A/ and reused by later runs.
# usage: bench/density.sh BUILD_DIR OUTDIR [L/A ...]   (default: 0.004/0.8 0.0003/0.2, the issue's coarser
#        and finer densities; the shipped meshes are the folder "real" of bench/quality.sh)
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
BUILD=$1 OUTDIR=$2
shift 2
DENSITIES=${*:-0.004/0.8 0.0003/0.2}
mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
for folder in ${DENSITY_FOLDERS:-real}; do
  for la in $DENSITIES; do
    L=${la%/*} A=${la#*/}
    dir="$OUTDIR/$folder@${L}_$A"
    mkdir -p "$dir"
    for step in "$DATA/$folder"/*.step; do
      name=$(basename "$step" .step)
      [ -f "$DATA/$folder/$name.gt.txt" ] || continue
      [ -s "$dir/$name.gt.txt" ] && continue  # already made
      if ! "$BUILD/cadseg" tessellate "$step" -o "$dir/$name" --relative --linear-deflection "$L" \
        --angular-deflection "$A" --quiet 2>"$dir/$name.err"; then
        echo "$folder@$la/$name: tessellate failed: $(cat "$dir/$name.err")" >&2
      fi
    done
    CADSEG_DATA=$OUTDIR bash "$HERE/bench/quality.sh" "$BUILD" "$folder@${L}_$A" |
      sed "s|^== $folder@${L}_$A|== $folder@$la|"
  done
done
