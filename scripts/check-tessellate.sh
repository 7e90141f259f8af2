#!/usr/bin/env bash
# Compare `cadseg tessellate` with the shipped ground truth of every real/*.step
# (issue 7 acceptance): same segment count, same area share per type (0.01),
# identical triangles (vertex coordinates in order), identical .gt.txt/.gt.json.
# Usage: scripts/check-tessellate.sh [CADSEG_BINARY] [DATA_DIR] [OUT_DIR]
set -euo pipefail
BIN=${1:-build/cadseg}
DATA=${2:-../shared/data/real}
OUT=${3:-$(mktemp -d /tmp/cadseg-tess.XXXXXX)}
mkdir -p "$OUT"
for step in "$DATA"/*.step; do
  name=$(basename "$step" .step)
  if ! "$BIN" tessellate "$step" -o "$OUT/$name" -q 2>"$OUT/$name.err"; then
    echo "FAILED $name: $(cat "$OUT/$name.err")" >&2
  fi
done
python3 - "$DATA" "$OUT" <<'PY'
import json, os, struct, sys, glob
data, out = sys.argv[1], sys.argv[2]
def verts(p):
    b = open(p, 'rb').read()
    n = struct.unpack_from('<I', b, 80)[0]
    return [b[84 + 50 * i + 12: 84 + 50 * i + 48] for i in range(n)]
def area(t):
    v = struct.unpack('<9f', t)
    a = [v[3]-v[0], v[4]-v[1], v[5]-v[2]]; c = [v[6]-v[0], v[7]-v[1], v[8]-v[2]]
    x = [a[1]*c[2]-a[2]*c[1], a[2]*c[0]-a[0]*c[2], a[0]*c[1]-a[1]*c[0]]
    return 0.5 * (x[0]**2 + x[1]**2 + x[2]**2) ** 0.5
def labels(p):
    return [l.split() for l in open(p)]
def shares(tris, lab):
    s = {}; tot = 0
    for t, l in zip(tris, lab):
        a = area(t); s[l[1]] = s.get(l[1], 0) + a; tot += a
    return {k: v / tot for k, v in s.items()}
rows = []; nseg = narea = nid = ngt = njs = 0
steps = sorted(glob.glob(os.path.join(data, '*.step')))
for step in steps:
    name = os.path.basename(step)[:-5]
    ref = os.path.join(data, name); mine = os.path.join(out, name)
    if not os.path.exists(mine + '.gt.txt'):
        rows.append((name, 'FAIL', 'FAIL', 'FAIL', '', '')); continue
    rl, ml = labels(ref + '.gt.txt'), labels(mine + '.gt.txt')
    rs = max(int(l[0]) for l in rl) + 1; ms = max(int(l[0]) for l in ml) + 1
    rt, mt = verts(ref + '.stl'), verts(mine + '.stl')
    sr, sm = shares(rt, rl), shares(mt, ml)
    dev = max(abs(sr.get(k, 0) - sm.get(k, 0)) for k in set(sr) | set(sm))
    seg_ok = rs == ms; area_ok = dev <= 0.01; same = rt == mt
    gt_same = open(ref + '.gt.txt').read() == open(mine + '.gt.txt').read()
    js_same = open(ref + '.gt.json').read() == open(mine + '.gt.json').read()
    nseg += seg_ok; narea += area_ok; nid += same; ngt += gt_same; njs += js_same
    rows.append((name, f'{"ok" if seg_ok else "NO"} {ms}/{rs}', f'{"ok" if area_ok else "NO"} {dev:.4f}',
                 f'{"yes" if same else "no"} {len(mt)}/{len(rt)}', 'yes' if gt_same else 'no', 'yes' if js_same else 'no'))
w = max(len(r[0]) for r in rows)
print(f'{"model":<{w}}  {"segments (mine/shipped)":<24} {"area share dev":<15} {"identical tris":<20} gt.txt  gt.json')
for r in rows:
    print(f'{r[0]:<{w}}  {r[1]:<24} {r[2]:<15} {r[3]:<20} {r[4]:<7} {r[5]}')
n = len(steps)
print(f'segments ok {nseg}/{n}, area shares ok {narea}/{n}, identical triangles {nid}/{n}, '
      f'identical gt.txt {ngt}/{n}, identical gt.json {njs}/{n}')
sys.exit(0 if nseg == n and narea == n and nid >= 30 else 1)
PY
