"""``python -m cadseg.batch MANIFEST_OR_DIR -o OUTDIR [--dask ADDRESS | --local-cluster N]``

Runs the parts of `cadseg batch` over a Dask distributed cluster: the same
part list (the library's listBatchParts), each part segmented by the
library's runBatchPart on a worker (the same outputs and the same JSON line
as `cadseg batch`), then OUTDIR/batch.jsonl with one line per part in part
order. Resumable like `cadseg batch`: a part whose OUTDIR/NAME.line.json
exists is not run again. Every worker must see the input and OUTDIR at the
same paths (a shared file system), and have this package installed.

Without --dask or --local-cluster the parts run one after another in this
process (no Dask needed).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import Any, Dict, Iterable, List, Optional, Sequence

from . import Error, _cadseg, _resolve_params


def _require_batch() -> None:
    if not getattr(_cadseg, "_have_batch", False):
        raise Error("this build of cadseg has no batch support (include/cadseg/batch.h); rebuild from a newer source")


def list_parts(manifest_or_dir: str) -> List[Any]:
    """The parts of a manifest or folder, in `cadseg batch`'s order (BatchPart: name, mesh_path, gt_path)."""
    _require_batch()
    return list(_cadseg._list_batch_parts(os.fspath(manifest_or_dir)))


def done_line(part: Any, out_dir: str, formats: Sequence[str] = ()) -> str:
    """The recorded JSON line of a finished part (the library's batchDoneLine), or "" when it has not finished."""
    _require_batch()
    return _cadseg._batch_done_line(part, os.fspath(out_dir), list(formats))


def _write_atomic(path: str, text: str) -> None:
    tmp = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp{os.getpid()}")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def run_part(part: Any, out_dir: str, params: Dict[str, Any], formats: Sequence[str] = (),
             weld_tolerance: float = 0.0, max_triangles: int = 100_000_000) -> str:
    """Segments one part with the library (runBatchPart) and returns its JSON line; never raises for a bad part."""
    _require_batch()
    return _cadseg._run_batch_part(part, os.fspath(out_dir), dict(params), list(formats), float(weld_tolerance),
                                   int(max_triangles))


def _summary(lines: Iterable[str]) -> str:
    rows = [json.loads(line) for line in lines]
    ok = [r for r in rows if r.get("status") == "ok"]
    scored = [r["scores"] for r in ok if r.get("scores")]
    out = f"{len(rows)} parts: {len(ok)} ok, {len(rows) - len(ok)} error"
    if scored:
        keys = ("seg_miou", "recall80", "precision80", "type_acc", "rand_index")
        means = "  ".join(f"{k} {sum(s[k] for s in scored) / len(scored):.4f}" for k in keys)
        out += f"; {len(scored)} scored, means: {means}"
    return out + "\n"


def run_batch(manifest_or_dir: str, out_dir: str, *, client: Any = None, params: Optional[Dict[str, Any]] = None,
              formats: Sequence[str] = (), weld_tolerance: float = 0.0, max_triangles: int = 100_000_000,
              retry_errors: bool = False, shard: Optional[str] = None, quiet: bool = True) -> List[str]:
    """Runs a batch and writes OUTDIR/batch.jsonl (batch.IofN.jsonl with shard "I/N"); returns its lines.

    client: a dask.distributed Client (parts run as its tasks, one per part)
    or None (in this process). params: registry key -> value (see cadseg)."""
    p = _resolve_params({}, params)
    p.setdefault("pipeline.threads", 1)  # as `cadseg batch --threads`: one thread a part
    _cadseg._check_params(p)  # a bad parameter fails here, not in every part
    parts = list_parts(manifest_or_dir)
    shard_i, shard_n = _parse_shard(shard)
    parts = [pt for k, pt in enumerate(parts) if k % shard_n == shard_i]
    os.makedirs(out_dir, exist_ok=True)
    lines = [done_line(pt, out_dir, formats) for pt in parts]
    if retry_errors:
        lines = [ln if ln and json.loads(ln).get("status") == "ok" else "" for ln in lines]
    todo = [k for k, ln in enumerate(lines) if not ln]
    for k in todo:  # a stale error line must not stand for a crashed rerun
        try:
            os.remove(_cadseg._batch_line_path(parts[k], out_dir))
        except FileNotFoundError:
            pass
    if not quiet:
        print(f"{len(parts)} parts: {len(parts) - len(todo)} done before, {len(todo)} to run", flush=True)
    args = (os.path.abspath(out_dir), p, list(formats), weld_tolerance, max_triangles)
    if client is None:
        for k in todo:
            lines[k] = run_part(parts[k], *args)
            if not quiet:
                print(lines[k], flush=True)
    else:
        from distributed import as_completed

        start = time.monotonic()
        futures = {client.submit(run_part, parts[k], *args, key=f"cadseg-part-{parts[k].name}", pure=False): k
                   for k in todo}
        for fut in as_completed(list(futures)):
            k = futures[fut]
            try:
                lines[k] = fut.result()
            except Exception as e:  # its worker died (or the task could not run): the part fails alone
                lines[k] = _cadseg._batch_error_line(parts[k], f"dask: {type(e).__name__}: {e}",
                                                     time.monotonic() - start)
                _write_atomic(_cadseg._batch_line_path(parts[k], out_dir), lines[k] + "\n")
            if not quiet:
                print(lines[k], flush=True)
    name = "batch.jsonl" if shard_n == 1 else f"batch.{shard_i}of{shard_n}.jsonl"
    _write_atomic(os.path.join(out_dir, name), "".join(ln + "\n" for ln in lines))
    if not quiet:
        print(_summary(lines), end="")
    return lines


def _parse_shard(shard: Optional[str]) -> "tuple[int, int]":
    if not shard:
        return 0, 1
    try:
        i, n = (int(x) for x in shard.split("/"))
    except ValueError:
        i, n = -1, 0
    if n <= 0 or not 0 <= i < n:
        raise Error(f"--shard '{shard}': expected i/n with 0 <= i < n (e.g. 0/4 .. 3/4)")
    return i, n


def _param_arg(text: str) -> "tuple[str, str]":
    key, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"--set '{text}': expected section.name=value")
    return key, value


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cadseg.batch", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input", metavar="MANIFEST_OR_DIR",
                    help="a folder of meshes (.stl/.obj/.ply/.off, recursively) or a manifest (one mesh path a line)")
    ap.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="output folder (created if missing)")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--dask", metavar="SCHEDULER_ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--local-cluster", type=int, metavar="N",
                       help="start a Dask LocalCluster of N worker processes (one thread each) on this machine")
    ap.add_argument("--format", action="append", default=[], help="extra outputs per part, as `cadseg batch --format`")
    ap.add_argument("--threads", type=int, default=1, help="threads per part (0 = all cores; default 1)")
    ap.add_argument("--shard", help="i/n: only the parts k with k %% n == i (writes batch.IofN.jsonl)")
    ap.add_argument("--retry-errors", action="store_true", help="also rerun the parts whose recorded status is error")
    ap.add_argument("--weld-tolerance", type=float, default=0.0, help="as `cadseg segment --weld-tolerance`")
    ap.add_argument("--max-triangles", type=int, default=100_000_000, help="parts with more triangles fail")
    ap.add_argument("--params", metavar="FILE.json", help="parameter file, as `cadseg segment --params`")
    ap.add_argument("--set", action="append", type=_param_arg, default=[], metavar="KEY=VALUE",
                    help="one registry parameter (cadseg params), e.g. --set split.rule=paper; after --params")
    ap.add_argument("--quiet", action="store_true", help="no progress lines and no summary")
    a = ap.parse_args(argv)
    try:
        params: Dict[str, Any] = {}
        if a.params:
            with open(a.params, encoding="utf-8") as f:
                for section, values in json.load(f).items():
                    for name, value in values.items():
                        params[f"{section}.{name}"] = value
        params.update(dict(a.set))
        params["pipeline.threads"] = a.threads
        t0 = time.monotonic()
        client = cluster = None
        if a.dask or a.local_cluster:
            from distributed import Client, LocalCluster

            if a.local_cluster:
                cluster = LocalCluster(n_workers=a.local_cluster, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
                client = Client(cluster)
            else:
                client = Client(a.dask)
        try:
            lines = run_batch(a.input, a.output, client=client, params=params, formats=a.format,
                              weld_tolerance=a.weld_tolerance, max_triangles=a.max_triangles,
                              retry_errors=a.retry_errors, shard=a.shard, quiet=a.quiet)
        finally:
            if client is not None:
                client.close()
            if cluster is not None:
                cluster.close()
        if not a.quiet:
            print(f"wrote {os.path.join(a.output, 'batch.jsonl')}: {len(lines)} lines ({time.monotonic() - t0:.1f} s)")
        return 0
    except Error as e:
        print(f"cadseg.batch: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
