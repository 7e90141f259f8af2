#!/usr/bin/env bash
# Issue 15's failure-mode reproductions (outside CI): bench/make_modes builds
# one or two B-rep parts per mode 1-5 with OCCT (bench/README.md says what
# each holds) as STEP into OUTDIR/step/, `cadseg tessellate` meshes each at
# the shared data's defaults (0.001 of the diagonal, 0.5 rad) with exact
# ground truth into OUTDIR/modeK/, each is checked against its B-rep (the
# ground truth's face count is make_modes' count and every face has
# triangles), and bench/quality.sh scores the folders: one "== modeK" table
# per mode, in its format, whose MEAN row is the mode's mean. Each optional
# L/A also meshes the parts at that relative linear / angular deflection (as
# bench/density.sh) into OUTDIR/modeK@L_A/, scored as "== modeK@L/A".
# usage: bench/modes.sh BUILD_DIR OUTDIR [L/A ...]   (make_modes: cmake --build BUILD_DIR --target make_modes)
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1 OUTDIR=$2
shift 2
MAKE_MODES="$BUILD/bench/make_modes"
[ -x "$MAKE_MODES" ] || { echo "modes.sh: $MAKE_MODES not built: cmake --build $BUILD --target make_modes" >&2; exit 2; }
[ -x "$BUILD/cadseg" ] || { echo "modes.sh: $BUILD/cadseg not built: cmake --build $BUILD --target cadseg" >&2; exit 2; }
mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
rm -rf "$OUTDIR"/step "$OUTDIR"/mode[1-5] "$OUTDIR"/mode[1-5]@*  # made afresh: all of it takes seconds
mkdir -p "$OUTDIR/step"
"$MAKE_MODES" "$OUTDIR/step" || echo "modes.sh: make_modes refused some parts (above); scoring the others" >&2
bad=0
# Meshes STEP as PREFIX (extra arguments: tessellate's density options) and
# checks the ground truth against the B-rep: same face count, none left empty.
mesh_and_check() {
  local step=$1 prefix=$2 name
  shift 2
  name=$(basename "$step" .step)
  mkdir -p "$(dirname "$prefix")"
  if ! "$BUILD/cadseg" tessellate "$step" -o "$prefix" --quiet "$@" 2>"$prefix.err"; then
    echo "$prefix: tessellate failed: $(cat "$prefix.err")" >&2
    return 1
  fi
  rm -f "$prefix.err"
  python3 - "$prefix" "$(cat "$OUTDIR/step/$name.faces")" <<'PY'
import collections, json, sys
prefix, faces = sys.argv[1], int(sys.argv[2])
gt = json.load(open(prefix + ".gt.json"))
ids = {int(line.split()[2]) for line in open(prefix + ".gt.txt")}
types = collections.Counter(s["type"] for s in gt["segments"])
name = "/".join(prefix.rsplit("/", 2)[1:])
print("%s: %d B-rep faces, %d triangles, %d segments (%s)" % (name, faces, gt["triangles"], len(gt["segments"]),
      ", ".join("%s %d" % kv for kv in sorted(types.items()))))
why = []
if gt["brep_faces"] != faces: why.append("ground truth has %d B-rep faces, the part %d" % (gt["brep_faces"], faces))
if gt["faces_without_triangles"]: why.append("faces without triangles: %s" % gt["faces_without_triangles"])
if len(ids) != faces: why.append("%d faces have triangles, of %d" % (len(ids), faces))
if why:
    sys.exit("%s: ground truth does not match the B-rep: %s" % (name, "; ".join(why)))
PY
}
for step in "$OUTDIR"/step/mode*.step; do
  [ -f "$step" ] || continue
  name=$(basename "$step" .step)
  mode=${name%%_*}
  mesh_and_check "$step" "$OUTDIR/$mode/$name" || bad=1
  for la in "$@"; do
    mesh_and_check "$step" "$OUTDIR/$mode@${la%/*}_${la#*/}/$name" --relative --linear-deflection "${la%/*}" \
      --angular-deflection "${la#*/}" || bad=1
  done
done
folders=()
for d in "$OUTDIR"/mode[1-5]; do [ -d "$d" ] && folders+=("$(basename "$d")"); done
for la in "$@"; do
  for d in "$OUTDIR"/mode[1-5]@"${la%/*}_${la#*/}"; do [ -d "$d" ] && folders+=("$(basename "$d")"); done
done
CADSEG_DATA=$OUTDIR bash "$HERE/bench/quality.sh" "$BUILD" "${folders[@]}" | sed -E 's|^(== mode[1-5]@[^_]*)_|\1/|'
exit $bad
