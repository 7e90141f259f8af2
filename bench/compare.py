#!/usr/bin/env python3
"""Paired comparison of two bench/quality.sh outputs (beyond the paper).

usage: bench/compare.py BEFORE.txt AFTER.txt [--tol 0.01] [--boot 10000] [--split bench/split.txt]

Per folder (the "== name" sections), for the models present in both files:
the paired deltas (after - before) of seg_miou and type_acc, their mean with
a bootstrap 95% interval (percentile, fixed seed: the same files give the
same output), the models whose delta is below -tol (worse by more than tol),
and the changed models' deltas. Exit status 1 when any model is worse by
more than tol or a folder's mean delta is negative, else 0.

With --split (the fixed tuning/validation list of the tuning protocol,
bench/README.md), each folder is reported as FOLDER/tuning and
FOLDER/validation (folders the list does not name, genuine and transferred,
are validation only; a density sweep's real@L/A as real), and the exit status
judges the validation halves alone:
a change is kept when they show it helps; the tuning rows show it is no lower
there.
Debian python3, standard library only.
"""
import argparse
import random
import sys

METRICS = ("seg_miou", "type_acc")


def parse(path):
    """{folder: {model: {column: float}}} from a quality.sh output."""
    folders, folder, cols = {}, None, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "==":
                folder, cols = w[1], None
                folders[folder] = {}
            elif folder is not None and w[0] == "model":
                cols = w[1:]
            elif folder is not None and cols and len(w) == len(cols) + 1 and w[0] != "MEAN":
                try:
                    folders[folder][w[0]] = {c: float(v) for c, v in zip(cols, w[1:])}
                except ValueError:
                    pass  # a summary line, not a model row
    return folders


def read_split(path):
    """{"folder/model": "tuning" | "validation"} from a split list."""
    half = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            w = line.split()
            if len(w) == 2 and not w[0].startswith("#"):
                half[w[1]] = w[0]
    return half


def split_folders(folders, half):
    """Each folder's models regrouped as FOLDER/tuning and FOLDER/validation."""
    out = {}
    for folder, models in folders.items():
        for model, row in models.items():
            h = half.get(f"{folder.split('@')[0]}/{model}", "validation")  # real@L/A: as real
            out.setdefault(f"{folder}/{h}", {})[model] = row
    return out


def bootstrap(deltas, reps, rng):
    """Percentile 95% interval of the mean of deltas."""
    n = len(deltas)
    means = sorted(sum(deltas[rng.randrange(n)] for _ in range(n)) / n for _ in range(reps))
    return means[int(0.025 * reps)], means[min(reps - 1, int(0.975 * reps))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--tol", type=float, default=0.01, help="a model is worse when its delta is below -tol")
    ap.add_argument("--boot", type=int, default=10000, help="bootstrap resamples")
    ap.add_argument("--seed", type=int, default=1, help="bootstrap seed")
    ap.add_argument("--split", help="tuning/validation list (bench/split.txt): report the halves, judge validation")
    a = ap.parse_args()
    before, after = parse(a.before), parse(a.after)
    if a.split:
        half = read_split(a.split)
        before, after = split_folders(before, half), split_folders(after, half)
    bad = False
    for folder in sorted(before):
        if folder not in after:
            continue
        models = sorted(set(before[folder]) & set(after[folder]))
        if not models:
            continue
        print(f"== {folder} ({len(models)} paired models)")
        for m in METRICS:
            rng = random.Random(a.seed)
            d = [after[folder][k][m] - before[folder][k][m] for k in models]
            mean = sum(d) / len(d)
            lo, hi = bootstrap(d, a.boot, rng)
            worse = [(k, x) for k, x in zip(models, d) if x < -a.tol]
            changed = [(k, x) for k, x in zip(models, d) if x != 0]
            print(f"{m:10s} mean delta {mean:+.5f}  95% CI [{lo:+.5f}, {hi:+.5f}]  changed {len(changed)}  "
                  f"worse by > {a.tol}: {len(worse)}")
            for k, x in changed:
                flag = "  WORSE" if x < -a.tol else ""
                print(f"    {k:45s} {before[folder][k][m]:.4f} -> {after[folder][k][m]:.4f}  {x:+.4f}{flag}")
            if not a.split or folder.endswith("/validation"):
                bad = bad or bool(worse) or mean < 0
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
