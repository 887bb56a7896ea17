#!/usr/bin/env python3
"""intact-mesh against `tetgen -pYQ` on the same surfaces, in turn, in one run.

For every valid OFF and OBJ model of ../shared/corpus (MANIFEST.tsv,
valid_solid == yes), or the files given, it runs both tools and prints per
model: wall seconds, success, tets, points added, and the time ratio
intact/tetgen.  The last line is the median ratio over the models of 10k to
300k triangles that both recovered (the issue's target: <= 0.5).

With --orders it instead runs intact-mesh with --steiner-order paper and
random (seeds 1..R) and prints suppression iterations and locked points,
the paper's claim (sections 3.1.2 and 3.2.2) measured on the corpus.
Each --intact-arg is passed on to every intact-mesh run of --orders
(--intact-arg --segment-point-removal --intact-arg off: the paper's Step 4).

usage: bench_recovery_vs_tetgen.py INTACT_MESH [--corpus DIR] [--orders [--seeds R] [--intact-arg ARG]...]
                                   [FILES...]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time


def corpus_models(corpus):
    """The valid OFF and OBJ models of the public corpus (shared/corpus beside the checkout).

    A clone without it gets a clear message, not a traceback: the benchmarks
    need the corpus or model files named on the command line.
    """
    manifest_path = os.path.join(corpus, "MANIFEST.tsv")
    if not os.path.isfile(manifest_path):
        sys.exit("the public corpus is not at %s (shared/corpus beside the checkout, not in a clone);"
                 " name it with --corpus DIR, or give model files" % os.path.normpath(corpus))
    models = []
    with open(manifest_path) as manifest:
        next(manifest)
        for line in manifest:
            column = line.rstrip("\n").split("\t")
            if len(column) > 9 and column[9] == "yes" and column[0].endswith((".off", ".obj")):
                models.append(os.path.join(corpus, column[0]))
    return models


def obj_to_off(path, out):
    """TetGen reads no OBJ: the v and f records, as OFF."""
    points, faces = [], []
    with open(path) as f:
        for line in f:
            part = line.split()
            if not part:
                continue
            if part[0] == "v":
                points.append(part[1:4])
            elif part[0] == "f":
                idx = [int(t.split("/")[0]) for t in part[1:]]
                faces.append([i - 1 if i > 0 else len(points) + i for i in idx])
    with open(out, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            f.write(" ".join(p) + "\n")
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def run(command, timeout):
    """Wall seconds and exit code of @p command ("timeout" if it was killed).

    The wait blocks, and a timer thread kills the child on time out.
    subprocess.run(timeout=...) would poll with sleeps of 0.5, 1, 2, 4, 8 ms
    and so on, which here rounded a 9 ms run up to 16 ms: for the small
    models the tools' times were mostly the poll's.
    """
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    expired = threading.Event()

    def kill():
        expired.set()
        child.kill()

    timer = threading.Timer(timeout, kill)
    timer.start()
    try:
        code = child.wait()
    finally:
        timer.cancel()
    seconds = time.perf_counter() - start
    return seconds, "timeout" if expired.is_set() else code


def first_count(path):
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].split()
            if line:
                return int(line[0])
    return 0


def intact_run(intact, model, work, extra=()):
    stats = os.path.join(work, "intact.json")
    if os.path.exists(stats):
        os.remove(stats)
    seconds, code = run([intact, model, "-o", os.path.join(work, "intact.msh"), "--stats", stats, "-q", *extra], 1800)
    report = json.load(open(stats)) if os.path.exists(stats) else {}
    return seconds, code, report


def compare(intact, models, work):
    print("%-34s %8s | %8s %4s %9s %7s | %8s %4s %9s %7s | %6s" % (
        "model", "tris", "intact_s", "ok", "tets", "steiner", "tetgen_s", "ok", "tets", "added", "ratio"))
    ratios = []
    for model in models:
        seconds, code, report = intact_run(intact, model, work)
        off = model
        if model.endswith(".obj"):
            off = os.path.join(work, "input.off")
            obj_to_off(model, off)
        elif True:
            off = os.path.join(work, "input.off")
            with open(model) as src, open(off, "w") as dst:
                dst.write(src.read())
        for suffix in (".1.node", ".1.ele", ".1.face"):
            stem = off[:-4] + suffix
            if os.path.exists(stem):
                os.remove(stem)
        t_seconds, t_code = run(["tetgen", "-pYQ", off], 1800)
        node, ele = off[:-4] + ".1.node", off[:-4] + ".1.ele"
        t_ok = t_code == 0 and os.path.exists(ele)
        t_tets = first_count(ele) if t_ok else 0
        triangles = report.get("input_triangles", 0)
        t_added = first_count(node) - report.get("input_vertices", 0) if t_ok else 0
        ok = code == 0
        ratio = seconds / t_seconds if t_seconds > 0 else float("nan")
        if ok and t_ok and 10000 <= triangles <= 300000:
            ratios.append(ratio)
        print("%-34s %8d | %8.3f %4s %9d %7d | %8.3f %4s %9d %7d | %6.2f" % (
            os.path.relpath(model, os.path.dirname(os.path.dirname(model))), triangles, seconds, "yes" if ok else code,
            report.get("tets", 0), report.get("interior_points", 0), t_seconds, "yes" if t_ok else t_code, t_tets,
            t_added, ratio))
        sys.stdout.flush()
    if ratios:
        print("median intact/tetgen time ratio over %d models of 10k-300k triangles: %.3f"
              % (len(ratios), statistics.median(ratios)))
    else:
        print("median intact/tetgen time ratio: no model of 10k-300k triangles recovered by both")


def orders(intact, models, work, seeds, extra):
    print("%-34s | %6s %6s %6s | %10s %10s %6s" % (
        "model", "paper:", "iter", "locked", "random:", "iter(mean)", "locked(mean)"))
    for model in models:
        # No retries: each figure is one order's own result.
        _, code, paper = intact_run(intact, model, work, ["--retries", "0", *extra])
        if not paper or paper.get("steiner_points_on_edges", 0) + paper.get("steiner_points_on_faces", 0) == 0:
            continue
        it, lk, ok = [], [], 0
        for seed in range(1, seeds + 1):
            _, rc, r = intact_run(intact, model, work,
                                  ["--steiner-order", "random", "--seed", str(seed), "--retries", "0", *extra])
            it.append(r.get("suppression_iterations", 0))
            lk.append(r.get("locked_points", 0))
            ok += rc == 0
        print("%-34s | %6s %6d %6d | %7d/%-2d %10.1f %6.1f" % (
            os.path.relpath(model, os.path.dirname(os.path.dirname(model))), "ok" if code == 0 else "FAIL",
            paper.get("suppression_iterations", 0), paper.get("locked_points", 0), ok, seeds,
            statistics.mean(it), statistics.mean(lk)))
        sys.stdout.flush()


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        return 0
    intact = args.pop(0)
    corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "corpus")
    mode, seeds, files, extra = "compare", 5, [], []
    while args:
        a = args.pop(0)
        if a == "--corpus":
            corpus = args.pop(0)
        elif a == "--orders":
            mode = "orders"
        elif a == "--seeds":
            seeds = int(args.pop(0))
        elif a == "--intact-arg":
            extra.append(args.pop(0))
        else:
            files.append(a)
    models = files or corpus_models(corpus)
    with tempfile.TemporaryDirectory() as work:
        if mode == "compare":
            compare(intact, models, work)
        else:
            orders(intact, models, work, seeds, extra)
    return 0


if __name__ == "__main__":
    sys.exit(main())
