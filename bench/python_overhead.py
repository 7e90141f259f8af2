#!/usr/bin/env python3
"""Issue 18: what cadseg.segment on numpy arrays adds to the library call
from C++ (target: at most 5%), median of REPS each, in the same run.

    PYTHONPATH=build/python python3 bench/python_overhead.py build MESH [REPS] [THREADS]

The C++ side is build/bench/segment_call (reads and welds MESH once, then
times segment(mesh, params) alone). The Python side times the whole
cadseg.segment(vertices, faces) call on read_mesh's arrays: array checks and
copies, the weld, segment(), the result's region array. The two sides
alternate, one C++ call then one Python call, so that drift in the
machine's load hits both alike. Also checks both found the same regions.
"""

import statistics
import subprocess
import sys
import time

import cadseg


def main() -> int:
    build, mesh = sys.argv[1], sys.argv[2]
    reps = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    threads = int(sys.argv[4]) if len(sys.argv) > 4 else 0
    v, f = cadseg.read_mesh(mesh)
    cpp, py = [], []
    regions = set()
    for _ in range(reps):
        out = subprocess.run([f"{build}/bench/segment_call", mesh, "1", str(threads)], check=True,
                             capture_output=True, text=True).stdout.split()
        cpp.append(float(out[0]))
        regions.add(int(out[1]))
        t0 = time.perf_counter()
        r = cadseg.segment(v, f, threads=threads)
        _ = r.region
        py.append(time.perf_counter() - t0)
        regions.add(len(r.regions))
    mc, mp = statistics.median(cpp), statistics.median(py)
    print(f"mesh {mesh}: {len(f)} triangles, {threads or 'all'} threads, {reps} runs each")
    print("C++ segment():          " + " ".join(f"{x:.3f}" for x in cpp) + f"  median {mc:.3f} s")
    print("Python cadseg.segment(): " + " ".join(f"{x:.3f}" for x in py) + f"  median {mp:.3f} s")
    print(f"overhead {100 * (mp - mc) / mc:+.1f}%  (regions: {sorted(regions)})")
    return 0 if len(regions) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
