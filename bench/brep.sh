#!/usr/bin/env bash
# B-rep export over shared data: `cadseg brep` on every model of each folder,
# then per folder valid/closed counts, faceted faces, volume error vs the
# mesh volume and (STEP read back) vs the source STEP's, mesh -> B-rep deviation (relative to the bounding-box
# diagonal), time, and the round trip (PREFIX.roundtrip.txt scored by
# `cadseg eval` against the ground truth, next to the `cadseg segment` score).
# usage: bench/brep.sh [BUILD_DIR] [FOLDER...]   (folders: synth real genuine)
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$HERE/build}
shift || true
FOLDERS=("$@")
[ ${#FOLDERS[@]} -gt 0 ] || FOLDERS=(synth)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
CADSEG="$BUILD/cadseg"
[ -x "$CADSEG" ] || { echo "brep.sh: $CADSEG not built" >&2; exit 2; }
OUT=${BREP_OUT:-$(mktemp -d)}
mkdir -p "$OUT"
for folder in "${FOLDERS[@]}"; do
  rows="$OUT/$folder.tsv"
  : >"$rows"
  for gt in "$DATA/$folder"/*.gt.txt; do
    name=$(basename "$gt" .gt.txt)
    mesh="$DATA/$folder/$name.stl"
    cmp=()
    [ -f "$DATA/$folder/$name.step" ] && cmp=(--compare-step "$DATA/$folder/$name.step")
    t0=$EPOCHREALTIME
    if ! "$CADSEG" brep "$mesh" -o "$OUT/$name" --quiet --threads 1 --check "${cmp[@]}" 2>"$OUT/$name.err"; then
      echo "$folder/$name: brep failed: $(cat "$OUT/$name.err")" >&2
      continue
    fi
    t1=$EPOCHREALTIME
    "$CADSEG" segment "$mesh" -o "$OUT/$name.seg" --quiet --threads 1
    rt=$("$CADSEG" eval "$gt" "$OUT/$name.roundtrip.txt" "$mesh" --json)
    sg=$("$CADSEG" eval "$gt" "$OUT/$name.seg.pred.txt" "$mesh" --json)
    diag=$(python3 -c "import json,sys;b=json.load(open(sys.argv[1]))['input']['bbox'];import math;print(math.dist(b['min'],b['max']))" "$OUT/$name.seg.json")
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$t0 $t1" "$diag" "$rt" "$sg" "$OUT/$name.brep.json" >>"$rows"
  done
  python3 - "$folder" "$rows" <<'PY'
import json, statistics, sys
folder, path = sys.argv[1], sys.argv[2]
rows = []
for line in open(path):
    name, t, diag, rt, sg, bj = line.rstrip("\n").split("\t")
    t0, t1 = map(float, t.split())
    rows.append((name, t1 - t0, float(diag), json.loads(rt), json.loads(sg), json.load(open(bj))))
print(f"# {folder}: {len(rows)} models")
print(f"{'model':12s} {'valid':>5s} {'solid':>5s} {'faces':>6s} {'facet':>6s} {'vol_err':>10s} {'vs_step':>10s} {'dev/diag':>9s} {'rt_miou':>7s} {'seg_miou':>8s} {'time_s':>7s}")
ve, vs, dv, ratio = [], [], [], []
for name, dt, diag, rt, sg, b in rows:
    v = b["volume_rel_error"]
    d = b["mesh_to_brep"]["max"] / diag
    src = b.get("source_step", {}).get("volume", 0)
    rb = b["step_readback"]["volume"]
    w = (rb - src) / src if src and b["solids"] else float("nan")
    if b["solids"]:
        ve.append(abs(v))
        if src: vs.append(abs(w))
    dv.append(d)
    if sg["seg_miou"] > 0:
        ratio.append(rt["seg_miou"] / sg["seg_miou"])
    print(f"{name[:12]:12s} {int(b['valid']):5d} {b['solids']:5d} {b['faces']:6d} {b['faces_by_type']['faceted']:6d} "
          f"{v:10.2e} {w:10.2e} {d:9.2e} {rt['seg_miou']:7.4f} {sg['seg_miou']:8.4f} {dt:7.2f}")
n = len(rows)
valid = sum(1 for r in rows if r[5]["valid"])
closed = sum(1 for r in rows if r[5]["closed"])
solid = sum(1 for r in rows if r[5]["valid"] and r[5]["solids"] and r[5]["closed"])
print(f"valid {valid}/{n}, mesh closed {closed}/{n}, valid closed solid {solid}/{closed}")
if vs: print(f"|volume error| of the STEP read back vs the source STEP: median {statistics.median(vs):.2e} max {max(vs):.2e}, within 0.1%: {sum(1 for x in vs if x <= 1e-3)}/{len(vs)}")
if ve: print(f"|volume error| vs mesh: median {statistics.median(ve):.2e} max {max(ve):.2e}")
if dv: print(f"mesh->B-rep max/diag: median {statistics.median(dv):.2e} max {max(dv):.2e}")
if ratio: print(f"round trip seg_miou / segment seg_miou: median {statistics.median(ratio):.4f} min {min(ratio):.4f}")
fac = sum(r[5]['faces_by_type']['faceted'] for r in rows)
print(f"faceted faces {fac} in {sum(1 for r in rows if r[5]['faceted_regions'])} models")
PY
done
