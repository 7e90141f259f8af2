#!/usr/bin/env bash
# Input-order check of issue 15 (outside CI): every model of the folders
# (default: real synth genuine) with its faces shuffled and each triangle's
# corners rotated (orientation kept; fixed seed), so that welding renumbers
# the vertices too, its ground truth permuted alike; scored by
# bench/quality.sh as folder FOLDER@shuffled. bench/compare.py pairs the
# output with a quality.sh run of the same binary on the shipped meshes:
# the same scores are the bar (issue 15: within 0.002).
# usage: bench/order.sh BUILD_DIR OUTDIR [FOLDER...]   (SEED: default 1)
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
DATA=${CADSEG_DATA:-$HERE/../shared/data}
BUILD=$1 OUTDIR=$2
shift 2
FOLDERS=("$@")
[ ${#FOLDERS[@]} -gt 0 ] || FOLDERS=(real synth genuine)
mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
for folder in "${FOLDERS[@]}"; do
  dir="$OUTDIR/$folder@shuffled"
  mkdir -p "$dir"
  python3 - "$DATA/$folder" "$dir" "${SEED:-1}" <<'PY'
import os, random, struct, sys
src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])

def read_stl(path):
    data = open(path, "rb").read()
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if len(data) == 84 + 50 * n:
            return [struct.unpack_from("<12f", data, 84 + 50 * i) for i in range(n)]
    tris, cur = [], []
    for line in data.decode("ascii", "replace").splitlines():
        w = line.split()
        if w and w[0] == "vertex":
            cur += [float(x) for x in w[1:4]]
            if len(cur) == 9:
                tris.append((0.0, 0.0, 0.0, *cur))
                cur = []
    return tris

for name in sorted(os.listdir(src)):
    if not name.endswith(".gt.txt"):
        continue
    base = name[:-len(".gt.txt")]
    out = os.path.join(dst, base)
    if os.path.exists(out + ".gt.txt"):
        continue  # made by an earlier run
    tris = read_stl(os.path.join(src, base + ".stl"))
    gt = open(os.path.join(src, name)).read().splitlines()
    if len(gt) != len(tris):
        sys.exit(f"order.sh: {base}: {len(gt)} labels for {len(tris)} triangles")
    rng = random.Random(f"{seed}/{base}")
    order = list(range(len(tris)))
    rng.shuffle(order)
    body = bytearray()
    for f in order:
        t = tris[f]
        r = rng.randrange(3)
        corners = [t[3 + 3 * ((r + k) % 3): 6 + 3 * ((r + k) % 3)] for k in range(3)]
        body += struct.pack("<3f", *t[0:3]) + b"".join(struct.pack("<3f", *c) for c in corners) + b"\0\0"
    with open(out + ".stl", "wb") as fh:
        fh.write(b"cadseg order.sh shuffled".ljust(80, b" ") + struct.pack("<I", len(order)) + bytes(body))
    with open(out + ".gt.txt", "w") as fh:
        fh.write("".join(gt[f] + "\n" for f in order))
    json_src = os.path.join(src, base + ".gt.json")
    if os.path.exists(json_src):
        with open(json_src) as a, open(out + ".gt.json", "w") as b:
            b.write(a.read())
PY
  CADSEG_DATA=$OUTDIR bash "$HERE/bench/quality.sh" "$BUILD" "$folder@shuffled"
done
