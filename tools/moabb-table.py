#!/usr/bin/env python3
"""Runs `mindstep-decoder evaluate --protocol moabb` on every subject of an EEGMMIDB folder
(subjects with the imagined left/right fist runs R04, R08, R12) and prints the per-subject AUC of
each decoder, mean +- SD, and paired comparisons (wins/losses, two-sided Wilcoxon signed-rank p)
of every decoder against TS+LR and CSP+LDA on the same folds.

usage: tools/moabb-table.py DATA_DIR [--binary build/bin/mindstep-decoder] [--seed 42]
                            [--decoders ts-lr,csp-lda,...] [--jobs 1]
"""
import argparse
import concurrent.futures
import itertools
import math
import os
import re
import statistics
import subprocess
import sys

RUNS = ("R04", "R08", "R12")
EXECUTED = ("R03", "R07", "R11")


def subjects(folder):
    found = set()
    for name in os.listdir(folder):
        m = re.fullmatch(r"(S\d{3})R\d{2}\.edf", name)
        if m:
            found.add(m.group(1))
    return sorted(s for s in found
                  if all(os.path.exists(os.path.join(folder, s + r + ".edf")) for r in RUNS))


def evaluate(binary, folder, subject, seed, decoders, executed):
    cmd = [binary, "evaluate", *[os.path.join(folder, subject + r + ".edf") for r in RUNS],
           "--protocol", "moabb", "--folds", "5", "--seed", str(seed)]
    extra = [os.path.join(folder, subject + r + ".edf") for r in EXECUTED]
    if executed and all(os.path.exists(f) for f in extra):
        cmd += ["--train-only", *extra]
    if decoders:
        cmd += ["--decoders", decoders]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    aucs = {}
    for line in out.splitlines():
        m = re.fullmatch(r"(\S+)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)", line.strip())
        if m:
            aucs[m.group(1)] = float(m.group(2))
        if line.startswith("warning:"):
            print(subject, line, file=sys.stderr)
    return subject, aucs


def wilcoxon_p(diffs):
    """Two-sided Wilcoxon signed-rank p (zeros dropped; exact up to 20 pairs, else normal)."""
    d = [x for x in diffs if abs(x) > 1e-12]
    n = len(d)
    if n == 0:
        return 1.0
    order = sorted(range(n), key=lambda i: abs(d[i]))
    ranks = [0.0] * n
    i = 0
    while i < n:  # mid-ranks for ties
        j = i
        while j + 1 < n and abs(abs(d[order[j + 1]]) - abs(d[order[i]])) < 1e-12:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2 + 1
        i = j + 1
    w_plus = sum(r for r, x in zip(ranks, d) if x > 0)
    total = n * (n + 1) / 2
    stat = min(w_plus, total - w_plus)
    if n <= 20:
        count = 0
        for signs in itertools.product((0, 1), repeat=n):
            s = sum(r for r, b in zip(ranks, signs) if b)
            if min(s, total - s) <= stat + 1e-9:
                count += 1
        return count / 2 ** n
    mean = total / 2
    sd = math.sqrt(n * (n + 1) * (2 * n + 1) / 24)
    z = (stat - mean) / sd
    return min(1.0, math.erfc(abs(z) / math.sqrt(2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("folder")
    ap.add_argument("--binary", default="build/bin/mindstep-decoder")
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--decoders", default="")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--with-executed", action="store_true",
                    help="add the executed-movement runs R03/R07/R11 to every training fold")
    a = ap.parse_args()
    subs = subjects(a.folder)
    if not subs:
        sys.exit(f"no subject with runs {', '.join(RUNS)} in {a.folder}")
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = dict(pool.map(lambda s: evaluate(a.binary, a.folder, s, a.seed, a.decoders, a.with_executed), subs))
    names = list(results[subs[0]].keys())
    print("ROC AUC, MOABB within-session 5-fold (seed %d), imagined left vs right fist%s" %
          (a.seed, ", executed runs in every training fold" if a.with_executed else ""))
    print("subject  " + "  ".join(f"{n:>14}" for n in names))
    for s in subs:
        print(f"{s}     " + "  ".join(f"{results[s][n]:14.3f}" for n in names))
    cols = {n: [results[s][n] for s in subs] for n in names}
    sd = lambda v: statistics.stdev(v) if len(v) > 1 else 0.0
    print("mean     " + "  ".join(f"{statistics.mean(cols[n]):14.3f}" for n in names))
    print("SD       " + "  ".join(f"{sd(cols[n]):14.3f}" for n in names))
    for ref in ("ts-lr", "csp-lda"):
        if ref not in cols:
            continue
        for n in names:
            if n == ref:
                continue
            diffs = [x - y for x, y in zip(cols[n], cols[ref])]
            wins = sum(d > 1e-12 for d in diffs)
            losses = sum(d < -1e-12 for d in diffs)
            print(f"{n} vs {ref}: mean diff {statistics.mean(diffs):+.3f}, wins {wins}, "
                  f"losses {losses}, ties {len(diffs) - wins - losses}, Wilcoxon p = "
                  f"{wilcoxon_p(diffs):.3g}")


if __name__ == "__main__":
    main()
