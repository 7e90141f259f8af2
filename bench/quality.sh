#!/usr/bin/env bash
# Segments every model of the shared data with default parameters and scores
# it: one row per model, then the means per folder.
# usage: bench/quality.sh [BUILD_DIR] [FOLDER...]   (folders: real synth genuine transferred)
# "transferred": the genuine exports of stl/ whose STEP is in real/ (same
# name), labelled here by `cadseg transfer` (refused ones are listed).
# SEGMENT_ARGS: extra `cadseg segment` options for an experiment (default
# none: the default parameters are what is scored).
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$HERE/build}
shift || true
FOLDERS=("$@")
[ ${#FOLDERS[@]} -gt 0 ] || FOLDERS=(real synth genuine transferred)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
CADSEG="$BUILD/cadseg"
[ -x "$CADSEG" ] || { echo "quality.sh: $CADSEG not built" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
# Labels the stl/ exports that have their STEP in real/ into $OUT/transferred.
transfer_exports() {
  mkdir -p "$OUT/transferred"
  for mesh in "$DATA"/stl/*; do
    local base name
    base=$(basename "$mesh")
    name=${base%.*}
    [ -f "$DATA/real/$name.step" ] || continue
    ln -s "$mesh" "$OUT/transferred/$name.stl"
    if ! "$CADSEG" transfer "$DATA/real/$name.step" "$mesh" -o "$OUT/transferred/$name" --quiet 2>"$OUT/$name.transfer.err"; then
      echo "transferred/$name: refused: $(cat "$OUT/$name.transfer.err")" >&2
    fi
  done
}
for folder in "${FOLDERS[@]}"; do
  rows="$OUT/$folder.tsv"
  : >"$rows"
  src="$DATA/$folder"
  if [ "$folder" = transferred ]; then transfer_exports; src="$OUT/transferred"; fi
  for gt in "$src"/*.gt.txt; do
    [ -f "$gt" ] || continue
    name=$(basename "$gt" .gt.txt)
    mesh="$src/$name.stl"
    t0=$EPOCHREALTIME
    # shellcheck disable=SC2086  # SEGMENT_ARGS is a list of options
    if ! "$CADSEG" segment "$mesh" -o "$OUT/$name" --quiet ${SEGMENT_ARGS:-} 2>"$OUT/$name.err"; then
      echo "$folder/$name: segment failed: $(cat "$OUT/$name.err")" >&2
      continue
    fi
    t1=$EPOCHREALTIME
    js=$("$CADSEG" eval "$gt" "$OUT/$name.pred.txt" "$mesh" --json --by-type)
    printf '%s\t%s\t%s\n' "$name" "$t0 $t1" "$js" >>"$rows"
  done
  python3 - "$folder" "$rows" <<'PY'
import json, sys
folder, path = sys.argv[1], sys.argv[2]
rows = []
for line in open(path):
    name, t, js = line.rstrip("\n").split("\t", 2)
    t0, t1 = map(float, t.split())
    rows.append((name, t1 - t0, json.loads(js)))
keys = ["seg_miou", "type_acc", "recall80", "precision80", "rand_index", "n_gt", "n_pred"]
w = max([len(n) for n, _, _ in rows] + [10])
print("== %s" % folder)
print("%-*s " % (w, "model") + " ".join("%11s" % k for k in keys) + "     time_s")
for name, t, r in rows:
    print("%-*s " % (w, name) + " ".join(("%11.4f" % r[k]) if isinstance(r[k], float) else ("%11d" % r[k]) for k in keys) + "  %9.3f" % t)
if rows:
    print("%-*s " % (w, "MEAN") + " ".join("%11.4f" % (sum(r[k] for _, _, r in rows) / len(rows)) for k in keys)
          + "  %9.3f" % (sum(t for _, t, _ in rows) / len(rows)))
    # Pooled over the folder's segments: the best IoU of the GT segments of
    # each type, and of the blends (sphere, torus, freeform) together.
    tot = {}
    for _, _, r in rows:
        for t, v in r.get("by_type", {}).items():
            c, s = tot.get(t, (0, 0.0))
            tot[t] = (c + v["segments"], s + v["best_iou_sum"])
    print("pooled best IoU by GT type: " + ", ".join("%s %.4f (%d)" % (t, s / c, c) for t, (c, s) in sorted(tot.items())))
    bc = sum(tot.get(t, (0, 0.0))[0] for t in ("sphere", "torus", "freeform"))
    bs = sum(tot.get(t, (0, 0.0))[1] for t in ("sphere", "torus", "freeform"))
    if bc:
        print("pooled best IoU of sphere/torus/freeform segments: %.4f (%d segments)" % (bs / bc, bc))
    worst = sorted(rows, key=lambda x: x[2]["seg_miou"])[:5]
    print("worst seg_miou: " + ", ".join("%s %.3f" % (n, r["seg_miou"]) for n, _, r in worst))
print("models: %d" % len(rows))
PY
done
