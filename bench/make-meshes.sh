#!/usr/bin/env bash
# Re-tessellates shared real parts with curved faces to about 100k and 1M
# triangles (the largest also to about 3M) for bench_pipeline and the scale
# checks of issue 14: OUTDIR/NAME.SIZE.{stl,gt.txt,gt.json}, the ground truth
# being what `cadseg tessellate` writes. Planar faces do not refine, so only
# parts with curved faces are listed. L (relative linear deflection) and A
# (angular deflection, rad) per part and size were found by trying: at these
# sizes A binds (count about 1/A^2), L is kept from binding (count about 1/L).
# usage: [PARTS='a b'] bench/make-meshes.sh BUILD_DIR OUTDIR [SIZE...]   (SIZE: 100k 1m 3m; default: 100k 1m;
#        PARTS: only these parts of the table)
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
BUILD=$1 OUTDIR=$2
shift 2
SIZES=${*:-100k 1m}
mkdir -p "$OUTDIR"
# part                                       L_100k A_100k  L_1m A_1m  L_3m A_3m (- = not made)
TABLE="
odri__lower_leg_structure_base               0.00033 0.13  3.3e-05 0.041  - -
occt__r0901_ec                               0.00032 0.13  3.2e-05 0.04  - -
so_arm100__Upper_arm_SO101                   0.00012 0.077  1.2e-05 0.024  - -
occt__bug29241                               0.00012 0.078  1.2e-05 0.025  - -
voron_trident__corner_ptfe_plate             6.9e-05 0.059  6.9e-06 0.019  - -
so_arm100__Trigger_SO101                     0.00013 0.081  1.3e-05 0.026  - -
kicad__Heatsink_AAVID_573300D00010G_TO-263   8.2e-05 0.064  8.2e-06 0.02  - -
fsr_dance_pad__inactive-panel-standoff       8.2e-05 0.064  8.2e-06 0.02  - -
occt__ec_turbine-A                           0.0001 0.071  1e-05 0.023  - -
occt__as1_motor                              0.00018 0.095  1.8e-05 0.03  - -
so_arm100__Motor_holder_SO101_Base           8.1e-05 0.063  8.1e-06 0.02  - -
voron0__Hotend_Mount_Bambu_X1C               0.00072 0.19  7.2e-05 0.06  2.4e-05 0.035
"
echo "$TABLE" | while read -r part l100k a100k l1m a1m l3m a3m; do
  [ -n "$part" ] || continue
  if [ -n "${PARTS:-}" ] && ! [[ " $PARTS " == *" $part "* ]]; then continue; fi
  for size in $SIZES; do
    case $size in 100k) L=$l100k A=$a100k ;; 1m) L=$l1m A=$a1m ;; 3m) L=$l3m A=$a3m ;;
      *) echo "unknown size $size (100k, 1m or 3m)" >&2; exit 2 ;; esac
    [ "$L" != "-" ] || continue
    out=$OUTDIR/$part.$size
    [ -s "$out.gt.json" ] && continue  # already made
    "$BUILD/cadseg" tessellate "$DATA/real/$part.step" -o "$out" --relative \
      --linear-deflection "$L" --angular-deflection "$A"
  done
done
