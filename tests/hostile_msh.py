#!/usr/bin/python3
"""Gmsh files for tests/test_hostile_inputs.sh, made with Debian's python3-gmsh.

usage: hostile_msh.py WORK_DIR
Writes into WORK_DIR:
- cube_bin41.msh: a unit cube's surface in binary MSH 4.1, one physical surface;
- mutant_NNN.msh: 40 copies of it, each with 1 to 8 bytes past the header
  replaced (seeded, so every run makes the same files);
- two_boxes.msh: two disjoint boxes, only the first one's surfaces in a
  physical group (the second box must still be meshed), and in
  two_boxes.triangles the number of triangles Gmsh made for both.
"""
import os
import random
import sys

import gmsh


def main():
    work = sys.argv[1]
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("cube")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.model.addPhysicalGroup(2, [s for _, s in gmsh.model.getEntities(2)], 7)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    gmsh.model.mesh.generate(2)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.option.setNumber("Mesh.Binary", 1)
    cube = os.path.join(work, "cube_bin41.msh")
    gmsh.write(cube)
    gmsh.model.remove()

    gmsh.model.add("two_boxes")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.addBox(3, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    first = [s for _, s in gmsh.model.getEntities(2)][:6]
    gmsh.model.addPhysicalGroup(2, first, 5)
    gmsh.model.mesh.generate(2)
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.option.setNumber("Mesh.SaveAll", 1)  # the untagged box's triangles too
    gmsh.write(os.path.join(work, "two_boxes.msh"))
    triangles = sum(len(t) for t in gmsh.model.mesh.getElementsByType(2)[0:1])
    open(os.path.join(work, "two_boxes.triangles"), "w").write("%d\n" % triangles)
    gmsh.finalize()

    data = open(cube, "rb").read()
    start = data.index(b"$EndMeshFormat") + len(b"$EndMeshFormat")
    rng = random.Random(20261224)
    for k in range(40):
        mutant = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            mutant[rng.randrange(start, len(mutant))] = rng.randrange(256)
        open(os.path.join(work, "mutant_%03d.msh" % k), "wb").write(mutant)


if __name__ == "__main__":
    main()
