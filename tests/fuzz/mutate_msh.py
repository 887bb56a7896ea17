#!/usr/bin/python3
"""Mutation run over Gmsh files through intact-mesh (not in CI).

usage: mutate_msh.py INTACT_MESH SECONDS [WORK_DIR]

libFuzzer sees only intact's own code in-process; the Gmsh SDK runs in the
uninstrumented plugin's child process, so its coverage cannot guide
mutations there.  This run instead mutates valid Gmsh files made by the
gmsh module (ASCII and binary MSH 2.2 and 4.1: byte changes, insertions,
deletions and truncations, seeded), runs intact-mesh on each, and
counts the outcomes.  Any exit code other than 0, 2 or 3 (a signal, a
hang past 60 s, exit 1) is a finding, and the file is kept.
"""
import os
import random
import subprocess
import sys
import tempfile
import time

import gmsh


def seeds(work):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("seed")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.addSphere(0.5, 0.5, 0.5, 0.25)
    gmsh.model.occ.fragment([(3, 1)], [(3, 2)])
    gmsh.model.occ.synchronize()
    gmsh.model.addPhysicalGroup(2, [s for _, s in gmsh.model.getEntities(2)], 7)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.4)
    gmsh.model.mesh.generate(2)
    files = []
    for version in (4.1, 2.2):
        for binary in (0, 1):
            gmsh.option.setNumber("Mesh.MshFileVersion", version)
            gmsh.option.setNumber("Mesh.Binary", binary)
            path = os.path.join(work, "seed_%s_%d.msh" % (version, binary))
            gmsh.write(path)
            files.append(open(path, "rb").read())
    gmsh.finalize()
    return files


def mutate(data, rng):
    data = bytearray(data)
    start = data.index(b"$EndMeshFormat") + 14 if b"$EndMeshFormat" in data else 0
    for _ in range(rng.randint(1, 8)):
        kind = rng.random()
        at = rng.randrange(start, len(data))
        if kind < 0.6:
            data[at] = rng.randrange(256)
        elif kind < 0.75:
            data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        elif kind < 0.9:
            del data[at:at + rng.randint(1, 8)]
        else:
            del data[at:]
    return bytes(data)


def main():
    intact, seconds = sys.argv[1], float(sys.argv[2])
    work = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    files = seeds(work)
    rng = random.Random(1)
    outcomes, findings, runs = {}, 0, 0
    crashes_contained = 0
    end = time.time() + seconds
    while time.time() < end:
        data = mutate(files[runs % len(files)], rng)
        path = os.path.join(work, "mutant.msh")
        open(path, "wb").write(data)
        try:
            done = subprocess.run([intact, path, "-o", os.path.join(work, "out.msh"), "-q"],
                                  capture_output=True, timeout=60)
            code = done.returncode
            crashes_contained += b"the Gmsh reader failed on this file (it died" in done.stderr
        except subprocess.TimeoutExpired:
            code = "timeout"
        runs += 1
        outcomes[code] = outcomes.get(code, 0) + 1
        if code not in (0, 2, 3):
            findings += 1
            os.rename(path, os.path.join(work, "finding_%d.msh" % findings))
    print("runs=%d outcomes=%s sdk_crashes_contained=%d findings=%d" % (runs, outcomes, crashes_contained, findings))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
