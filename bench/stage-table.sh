#!/usr/bin/env bash
# Per-stage milliseconds and peak RSS of `cadseg segment` on every *.stl of a
# folder (bench/make-meshes.sh output), as markdown rows for bench/README.md:
# stage times from PREFIX.json's `timings`, wall and peak RSS from
# /usr/bin/time -v. Scratch output goes to a temporary folder.
# usage: bench/stage-table.sh BUILD_DIR MESH_DIR [cadseg segment options, e.g. --threads 1]
set -euo pipefail
BUILD=$1 DIR=$2
shift 2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "| mesh | triangles | read | split | §4 | curvature | mean shift | typing | total (JSON) | wall | peak RSS MB | bytes/triangle |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for m in "$DIR"/*.stl; do
  n=$(basename "$m" .stl)
  /usr/bin/time -v "$BUILD/cadseg" segment "$m" -o "$TMP/$n" --quiet "$@" 2>"$TMP/$n.time" >/dev/null
  python3 - "$TMP/$n.json" "$TMP/$n.time" "$n" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1])); t = j["timings"]; tv = open(sys.argv[2]).read()
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1)) * 1024
w = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", tv).group(1).split(":")
wall = sum(float(x) * 60 ** i for i, x in enumerate(reversed(w)))
f = j["stats"]["f"]
ms = lambda k: f"{1e3 * t[k]:.0f}"
print(f"| {sys.argv[3]} | {f:,} | {ms('read')} | {ms('T_c')} | {ms('T_s')} | {ms('T_u')} | {ms('T_m')} | "
      f"{ms('typing')} | {ms('total')} | {1e3 * wall:.0f} | {rss / 2**20:.0f} | {rss / f:.0f} |")
PY
done
