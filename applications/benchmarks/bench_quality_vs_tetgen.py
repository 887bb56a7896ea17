#!/usr/bin/env python3
"""Element quality of `intact-mesh --refine` against `tetgen -pYq1.4`, in one run.

For every valid OFF and OBJ model of ../shared/corpus (or the files given)
it runs both tools in turn with the same radius-edge bound, measures both
outputs with the same code (intact-check, which also checks that the
boundary is the input), and prints per model: wall seconds, tets, the
worst dihedral angle, the mean gamma-quality and the time ratio
intact/tetgen.  The summary counts the models where intact's worst angle
and mean gamma are at least TetGen's and gives the median time ratio (the
issue's targets: every model, and <= 1.0).

With --plots DIR it also writes DIR/<model>.svg: intact's dihedral-angle
distribution over TetGen's.

Where both tools take under a second, the pair of runs is repeated (--repeat
N, default 5, in turn) and each tool's fastest time is kept: at a few
milliseconds this VM's noise is as large as the times, and the median ratio
over the corpus is mostly such models.  The outputs are the same each time
(both tools are deterministic).

--intact-args "..." adds options to intact-mesh's command (for example
"--raise-worst on"); TetGen's stays the same.

usage: bench_quality_vs_tetgen.py BUILD_DIR [--quality R] [--repeat N] [--plots DIR] [--corpus DIR]
                                  [--intact-args "..."] [FILES...]
"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_recovery_vs_tetgen import corpus_models, obj_to_off, run  # noqa: E402


def check(intact_check, surface, volume, work, plot=None, against=None):
    out = os.path.join(work, "check.json")
    if os.path.exists(out):
        os.remove(out)
    command = [intact_check, surface, volume, "--json", out]
    if plot:
        command += ["--plot", plot, "--against", against]
    run(command, 600)
    return json.load(open(out)) if os.path.exists(out) else {}


def plot(intact_check, name, off, mine, theirs, work, svg):
    """The dihedral-angle plot, its title and legend naming the model and the tools, not temporary files."""
    shutil.copyfile(off, os.path.join(work, name + ".off"))
    shutil.copyfile(theirs, os.path.join(work, "tetgen.mesh"))
    subprocess.run([intact_check, name + ".off", os.path.relpath(mine, work), "--plot", svg, "--against",
                    "tetgen.mesh"], cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.remove(os.path.join(work, name + ".off"))
    os.remove(os.path.join(work, "tetgen.mesh"))


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        return 0
    build = args.pop(0)
    intact = os.path.join(build, "applications", "intact-mesh")
    intact_check = os.path.join(build, "applications", "intact-check")
    corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "corpus")
    quality, plots, files, repeat, extra = "1.4", None, [], 5, []
    while args:
        a = args.pop(0)
        if a == "--corpus":
            corpus = args.pop(0)
        elif a == "--quality":
            quality = args.pop(0)
        elif a == "--repeat":
            repeat = max(1, int(args.pop(0)))
        elif a == "--intact-args":
            extra = args.pop(0).split()
        elif a == "--plots":
            plots = args.pop(0)
            os.makedirs(plots, exist_ok=True)
        else:
            files.append(a)
    models = files or corpus_models(corpus)
    print("%-30s | %7s %8s %7s %6s %5s | %7s %8s %7s %6s %5s | %5s %5s %5s" % (
        "model", "intact", "tets", "dih_min", "g_avg", "ok", "tetgen", "tets", "dih_min", "g_avg", "ok",
        "dih>=", "g>=", "time"))
    ratios, angle_wins, gamma_wins, both = [], 0, 0, 0
    with tempfile.TemporaryDirectory() as work:
        for model in models:
            off = os.path.join(work, "input.off")
            if model.endswith(".obj"):
                obj_to_off(model, off)
            else:
                with open(model) as src, open(off, "w") as dst:
                    dst.write(src.read())
            mine = os.path.join(work, "intact.mesh")
            theirs = os.path.join(work, "input.1.mesh")
            for f in (mine, theirs):
                if os.path.exists(f):
                    os.remove(f)
            mine_command = [intact, off, "-o", mine, "--refine", "--quality", quality, "-q"] + extra
            their_command = ["tetgen", "-pYq" + quality, "-gQ", off]
            seconds, code = run(mine_command, 1800)
            t_seconds, t_code = run(their_command, 1800)
            for _ in range(repeat - 1):
                if max(seconds, t_seconds) >= 1.0:
                    break
                seconds = min(seconds, run(mine_command, 1800)[0])
                t_seconds = min(t_seconds, run(their_command, 1800)[0])
            name = os.path.splitext(os.path.basename(model))[0]
            a = check(intact_check, off, mine, work) if code == 0 else {}
            b = check(intact_check, off, theirs, work) if os.path.exists(theirs) else {}
            if plots and a and b:
                plot(intact_check, name, off, mine, theirs, work, os.path.abspath(os.path.join(plots, name + ".svg")))
            qa, qb = a.get("quality", {}), b.get("quality", {})
            ok_a, ok_b = a.get("valid", False), b.get("valid", False)
            ratio = seconds / t_seconds if t_seconds > 0 else float("nan")
            line = "%-30s | %7.2f %8d %7.3f %6.3f %5s | %7.2f %8d %7.3f %6.3f %5s |" % (
                name[:30], seconds, a.get("tets", 0), qa.get("dihedral_min", 0), qa.get("gamma_avg", 0),
                "yes" if ok_a else code, t_seconds, b.get("tets", 0), qb.get("dihedral_min", 0),
                qb.get("gamma_avg", 0), "yes" if ok_b else t_code)
            if ok_a and ok_b:
                both += 1
                win_a = qa["dihedral_min"] >= qb["dihedral_min"]
                win_g = qa["gamma_avg"] >= qb["gamma_avg"]
                angle_wins += win_a
                gamma_wins += win_g
                ratios.append(ratio)
                line += " %5s %5s %5.2f" % ("yes" if win_a else "NO", "yes" if win_g else "NO", ratio)
            print(line)
            sys.stdout.flush()
    print("both valid on %d of %d models; intact's worst dihedral >= TetGen's on %d, mean gamma >= on %d"
          % (both, len(models), angle_wins, gamma_wins))
    if ratios:
        print("median intact/tetgen time ratio: %.3f" % statistics.median(ratios))
    return 0


if __name__ == "__main__":
    sys.exit(main())
