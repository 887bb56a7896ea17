#!/usr/bin/env python3
"""Wall time of two or more intact-mesh builds on the same corpus models, in turn.

A change that costs a few percent is lost in this VM's noise when the
quality benchmark's ratios against TetGen are compared across runs (the
same build gave median ratios from 0.81 to 0.92 in one session).  This
script runs the builds alternately on each model, keeps each build's
fastest of N runs, and prints each model's time ratio to the first build,
then the median of those ratios and the ratio of the summed times.  Each
run's wait blocks (bench_recovery_vs_tetgen.run()): until session 20 this
script used subprocess.run(timeout=...), whose polling rounded every time
up to its sleeps of up to 50 ms, so the smaller models' ratios were mostly
the poll's.

usage: compare_builds.py [--runs N] [--all] [--args "..."] INTACT_MESH_A INTACT_MESH_B [...]

By default the four large models (boot, hammer, nefertiti-lowres, cheese)
are left out, as their times are not what decides the median, and the
arguments are those of the quality benchmark: --refine --quality 1.4.
"""
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_recovery_vs_tetgen import corpus_models, run  # noqa: E402

LARGE = ("boot", "hammer", "nefertiti", "cheese")


def main():
    args = sys.argv[1:]
    runs, include_large, extra = 5, False, ["--refine", "--quality", "1.4"]
    builds = []
    while args:
        a = args.pop(0)
        if a in ("-h", "--help"):
            print(__doc__)
            return 0
        if a == "--runs":
            runs = int(args.pop(0))
        elif a == "--all":
            include_large = True
        elif a == "--args":
            extra = args.pop(0).split()
        else:
            builds.append(a)
    if len(builds) < 2:
        print(__doc__)
        return 1
    corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "corpus")
    models = [m for m in corpus_models(corpus) if include_large or not any(x in m for x in LARGE)]
    times = {b: [] for b in builds}
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "out.msh")
        for m in models:
            best = {b: float("inf") for b in builds}
            for _ in range(runs):
                for b in builds:
                    seconds, _ = run([b, m, "-o", out, "-q"] + extra, 600)
                    best[b] = min(best[b], seconds)
            for b in builds:
                times[b].append(best[b])
            print("%-28s %s  %s" % (os.path.basename(m), " ".join("%8.4f" % best[b] for b in builds),
                                   " ".join("%6.3f" % (best[b] / best[builds[0]]) for b in builds[1:])), flush=True)
    for b in builds[1:]:
        ratios = [x / y for x, y in zip(times[b], times[builds[0]])]
        print("%s / %s: median ratio %.3f, summed times %.3f" % (b, builds[0], statistics.median(ratios),
                                                                 sum(times[b]) / sum(times[builds[0]])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
