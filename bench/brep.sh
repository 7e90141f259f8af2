#!/usr/bin/env bash
# B-rep export over shared data: `cadseg brep` on every model of each folder,
# then per folder valid/closed counts, faceted faces, volume error vs the
# mesh volume and (STEP read back) vs the source STEP's, mesh -> B-rep deviation (relative to the bounding-box
# diagonal), the B-rep -> source STEP distance (brep_to_source.max over the
# mesh's nominal chordal deflection, gt.json's mesh.linear_deflection) and the
# input mesh's own (mesh_to_source.max over it), time, and the round trip (PREFIX.roundtrip.txt scored by
# `cadseg eval` against the ground truth, next to the `cadseg segment` score).
# Also B-spline faces and the share of the mesh area on analytic or B-spline
# faces (the area of the `cadseg segment` regions not faceted in brep.json).
# usage: bench/brep.sh [BUILD_DIR] [FOLDER...]   (folders: synth real genuine)
# Radius errors: each region whose face is a cylinder, sphere or torus (cone:
# half-angle) against the gt.json segment it is matched to (mutual majority
# of triangles, same type): relative radius error (a torus: the larger of
# major and minor), cone half-angle error in degrees.
# BREP_NAMES="a b ...": only those models of each folder.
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
    if [ -n "${BREP_NAMES:-}" ] && [[ " $BREP_NAMES " != *" $name "* ]]; then continue; fi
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
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$t0 $t1" "$diag" "$rt" "$sg" "$OUT/$name.brep.json" "$mesh $OUT/$name.seg.pred.txt $gt" >>"$rows"
  done
  python3 - "$folder" "$rows" <<'PY'
import json, math, statistics, struct, sys
folder, path = sys.argv[1], sys.argv[2]

def area_on_surfaces(stl, pred, b):
    # Share of the mesh area in regions with a face on a surface (not faceted).
    with open(stl, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    labels = [int(l.split()[0]) for l in open(pred)]
    faceted = {r["region"]: r["faceted"] for r in b["regions"]}
    tot = on = 0.0
    for i, t in enumerate(struct.iter_unpack("<12fH", data[84:84 + 50 * n])):
        a = [t[3] - t[6], t[4] - t[7], t[5] - t[8]]
        c = [t[9] - t[3], t[10] - t[4], t[11] - t[5]]
        x = 0.5 * math.sqrt((a[1]*c[2]-a[2]*c[1])**2 + (a[2]*c[0]-a[0]*c[2])**2 + (a[0]*c[1]-a[1]*c[0])**2)
        tot += x
        if labels[i] >= 0 and not faceted.get(labels[i], True): on += x
    return on / tot if tot else 0.0

def deflection(gt):
    m = json.load(open(gt[:-len(".gt.txt")] + ".gt.json")).get("mesh") or {}
    return m.get("linear_deflection") if not m.get("occt_relative") else None

def param_errors(pred, gt, b):
    # (relative radius errors, cone half-angle errors in degrees) of the
    # analytic faces matched one to one to a ground-truth segment.
    from collections import Counter
    pl = [int(l.split()[0]) for l in open(pred)]
    gl = [int(l.split()[0]) for l in open(gt)]
    segs = {s["id"]: s for s in json.load(open(gt[:-len(".gt.txt")] + ".gt.json"))["segments"]}
    pair = Counter(zip(pl, gl))
    best_g, best_p = {}, {}
    for (p, g), n in sorted(pair.items()):
        if n > best_g.get(p, (0, 0))[0]: best_g[p] = (n, g)
        if n > best_p.get(g, (0, 0))[0]: best_p[g] = (n, p)
    rad, ang = [], []
    for r in b["regions"]:
        p = r["region"]
        if r["faceted"] or p not in best_g: continue
        g = best_g[p][1]
        if best_p[g][1] != p or segs[g]["type"] != r["type"]: continue
        q, t = r["params"], segs[g]["params"]
        if r["type"] in ("cylinder", "sphere"):
            rad.append(abs(q["radius"] - t["radius"]) / t["radius"])
        elif r["type"] == "torus":
            rad.append(max(abs(q[k] - t[k]) / t[k] for k in ("major", "minor")))
        elif r["type"] == "cone":
            ang.append(math.degrees(abs(q["half_angle"] - t["half_angle"])))
    return rad, ang

rows = []
for line in open(path):
    name, t, diag, rt, sg, bj, sp = line.rstrip("\n").split("\t")
    t0, t1 = map(float, t.split())
    b = json.load(open(bj))
    stl, pred, gt = sp.split()
    rows.append((name, t1 - t0, float(diag), json.loads(rt), json.loads(sg), b, area_on_surfaces(stl, pred, b), param_errors(pred, gt, b), deflection(gt)))
print(f"# {folder}: {len(rows)} models")
print(f"{'model':12s} {'valid':>5s} {'solid':>5s} {'faces':>6s} {'facet':>6s} {'bspl':>4s} {'area_on':>7s} {'vol_err':>10s} {'vs_step':>10s} {'dev/diag':>9s} {'b2s/defl':>8s} {'m2s/defl':>8s} {'rt_miou':>7s} {'seg_miou':>8s} {'time_s':>7s}")
ve, vs, dv, ratio, b2s, m2s = [], [], [], [], [], []
for name, dt, diag, rt, sg, b, ar, pe, defl in rows:
    src_d = b.get("source_step", {})
    x = src_d["brep_to_source"]["max"] / defl if "brep_to_source" in src_d and defl else float("nan")
    y = src_d["mesh_to_source"]["max"] / defl if "mesh_to_source" in src_d and defl else float("nan")
    if x == x and y == y:
        b2s.append(x)
        m2s.append(y)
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
          f"{b['faces_by_type'].get('bspline', 0):4d} {ar:7.4f} {v:10.2e} {w:10.2e} {d:9.2e} {x:8.3f} {y:8.3f} {rt['seg_miou']:7.4f} {sg['seg_miou']:8.4f} {dt:7.2f}")
n = len(rows)
valid = sum(1 for r in rows if r[5]["valid"])
closed = sum(1 for r in rows if r[5]["closed"])
solid = sum(1 for r in rows if r[5]["valid"] and r[5]["solids"] and r[5]["closed"])
print(f"valid {valid}/{n}, mesh closed {closed}/{n}, valid closed solid {solid}/{closed}")
if vs: print(f"|volume error| of the STEP read back vs the source STEP: median {statistics.median(vs):.2e} max {max(vs):.2e}, within 0.1%: {sum(1 for x in vs if x <= 1e-3)}/{len(vs)}")
if ve: print(f"|volume error| vs mesh: median {statistics.median(ve):.2e} max {max(ve):.2e}")
if dv: print(f"mesh->B-rep max/diag: median {statistics.median(dv):.2e} max {max(dv):.2e}")
if b2s:
    print(f"B-rep->source STEP max / mesh deflection: median {statistics.median(b2s):.3f} max {max(b2s):.3f}, at most 1: {sum(1 for x in b2s if x <= 1)}/{len(b2s)}")
    print(f"the mesh's own (mesh->source max / deflection): median {statistics.median(m2s):.3f} max {max(m2s):.3f}, at most 1: {sum(1 for x in m2s if x <= 1)}/{len(m2s)}; B-rep no farther than the mesh: {sum(1 for x, y in zip(b2s, m2s) if x <= y)}/{len(b2s)}")
if ratio: print(f"round trip seg_miou / segment seg_miou: median {statistics.median(ratio):.4f} min {min(ratio):.4f}")
fac = sum(r[5]['faces_by_type']['faceted'] for r in rows)
print(f"faceted faces {fac} in {sum(1 for r in rows if r[5]['faceted_regions'])} models")
bsp = sum(r[5]['faces_by_type'].get('bspline', 0) for r in rows)
print(f"B-spline faces {bsp} in {sum(1 for r in rows if r[5]['faces_by_type'].get('bspline', 0))} models")
ars = [r[6] for r in rows]
if ars: print(f"area on analytic or B-spline faces: median {statistics.median(ars):.4f} min {min(ars):.4f}, at least 99%: {sum(1 for x in ars if x >= 0.99)}/{len(ars)}")
one = sum(1 for r in rows for g in r[5]["regions"] if g["region"] >= 0 and not g["faceted"] and g["brep_faces"] == 1 and g["type"] != "bspline")
ana = sum(1 for r in rows for g in r[5]["regions"] if g["region"] >= 0 and g.get("region_type", g["type"]) != "freeform")
print(f"analytic regions as one face of their type: {one}/{ana}")
rad = [x for r in rows for x in r[7][0]]
ang = [x for r in rows for x in r[7][1]]
if rad: print(f"radius error (cylinder, sphere, torus; relative): {len(rad)} faces, median {statistics.median(rad):.2e} max {max(rad):.2e}, within 0.1%: {sum(1 for x in rad if x <= 1e-3)}/{len(rad)}")
if ang: print(f"cone half-angle error: {len(ang)} faces, median {statistics.median(ang):.4f} max {max(ang):.4f} deg, within 0.05 deg: {sum(1 for x in ang if x <= 0.05)}/{len(ang)}")
PY
done
