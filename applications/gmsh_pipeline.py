#!/usr/bin/python3
"""Gmsh-driven preprocessing, end to end: Gmsh builds and meshes the surfaces, intact fills the volumes.

1. The Gmsh Python API (Debian's python3-gmsh; run with /usr/bin/python3)
   builds a channel [0, 4] x [0, 1] x [0, 1] with an embedded sphere,
   fragments them into two volumes that share the sphere as an interface,
   and meshes the surfaces.
2. The surface triangles go to intact-mesh three ways: a TetGen .smesh
   with one facet marker per Gmsh surface, and Gmsh's own .msh files in
   versions 4.1 and 2.2 with one physical surface per Gmsh surface (read
   through the Gmsh SDK).  Each run fills both regions (`-o volume.msh
   --interface-elements`, so that the sphere's triangles are written too).
3. Gmsh reads the volume mesh back and the script checks, by coordinates,
   that every surface triangle Gmsh made is a triangle of the output, in
   the physical surface of the Gmsh surface's own number, that the one
   surface whose triangles lie between two physical volumes is the
   sphere's, that there are two physical volumes, and that the tets'
   volume is the channel's.

usage: gmsh_pipeline.py INTACT_MESH [WORK_DIR] [--size H]
Exit code 0 when every check passes, 1 otherwise.
"""
import os
import subprocess
import sys
import tempfile

import gmsh


def surface_mesh(size):
    """Nodes {tag: xyz} and triangles [(surface, (n1, n2, n3))] of the channel with a sphere."""
    gmsh.model.add("channel")
    box = gmsh.model.occ.addBox(0, 0, 0, 4, 1, 1)
    ball = gmsh.model.occ.addSphere(1.5, 0.5, 0.5, 0.3)
    gmsh.model.occ.fragment([(3, box)], [(3, ball)])
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.model.mesh.generate(2)
    for _, surface in gmsh.model.getEntities(2):
        gmsh.model.addPhysicalGroup(2, [surface], surface)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): tuple(coords[3 * i:3 * i + 3]) for i, t in enumerate(tags)}
    triangles = []
    for _, surface in gmsh.model.getEntities(2):
        types, _, element_nodes = gmsh.model.mesh.getElements(2, surface)
        for kind, flat in zip(types, element_nodes):
            assert kind == 2, "Gmsh made a non-triangle surface element"
            for k in range(0, len(flat), 3):
                triangles.append((surface, tuple(int(n) for n in flat[k:k + 3])))
    return nodes, triangles


def write_smesh(path, nodes, triangles):
    index = {tag: i for i, tag in enumerate(sorted(nodes))}
    with open(path, "w") as f:
        f.write("%d 3 0 0\n" % len(nodes))
        for tag in sorted(nodes):
            f.write("%d %.17g %.17g %.17g\n" % ((index[tag],) + nodes[tag]))
        f.write("%d 1\n" % len(triangles))
        for surface, (a, b, c) in triangles:
            f.write("3 %d %d %d %d\n" % (index[a], index[b], index[c], surface))
        f.write("0\n0\n")


def read_surface_file(path):
    """Nodes and (physical surface, node triple) triangles of a surface .msh, as Gmsh reads them."""
    gmsh.model.add(os.path.basename(path))
    gmsh.merge(path)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): tuple(coords[3 * i:3 * i + 3]) for i, t in enumerate(tags)}
    triangles = []
    for dim, physical in gmsh.model.getPhysicalGroups(2):
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, physical):
            _, _, element_nodes = gmsh.model.mesh.getElements(2, entity)
            for flat in element_nodes:
                for k in range(0, len(flat), 3):
                    triangles.append((physical, tuple(int(n) for n in flat[k:k + 3])))
    return nodes, triangles


def read_back(path):
    """Triangles {sorted coordinate triple: {(kind, physical surface)}}, kind "interface" for a triangle
    between two physical volumes, and the physical volume tags and the tets' volume of a .msh file."""
    gmsh.model.add("result")
    gmsh.merge(path)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = {int(t): tuple(coords[3 * i:3 * i + 3]) for i, t in enumerate(tags)}
    sides = {}  # tet face: the physical volumes of the tets it bounds
    volume = 0.0
    for _, entity in gmsh.model.getEntities(3):
        physical = tuple(gmsh.model.getPhysicalGroupsForEntity(3, entity))
        _, _, element_nodes = gmsh.model.mesh.getElements(3, entity)
        for flat in element_nodes:
            for k in range(0, len(flat), 4):
                p = [xyz[int(n)] for n in flat[k:k + 4]]
                for skip in range(4):
                    key = tuple(sorted(p[i] for i in range(4) if i != skip))
                    sides.setdefault(key, set()).add(physical)
                u = [p[1][i] - p[0][i] for i in range(3)]
                v = [p[2][i] - p[0][i] for i in range(3)]
                w = [p[3][i] - p[0][i] for i in range(3)]
                volume += abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                              + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6
    faces = {}
    for dim, physical in gmsh.model.getPhysicalGroups(2):
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, physical):
            _, _, element_nodes = gmsh.model.mesh.getElements(2, entity)
            for flat in element_nodes:
                for k in range(0, len(flat), 3):
                    key = tuple(sorted(xyz[int(n)] for n in flat[k:k + 3]))
                    kind = "interface" if len(sides.get(key, ())) == 2 else "boundary"
                    faces.setdefault(key, set()).add((kind, physical))
    volumes = [tag for _, tag in gmsh.model.getPhysicalGroups(3)]
    return faces, volumes, volume


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        return 0
    intact = args.pop(0)
    size = 0.2
    if "--size" in args:
        i = args.index("--size")
        size = float(args[i + 1])
        del args[i:i + 2]
    work = args[0] if args else tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        nodes, triangles = surface_mesh(size)
        inputs = [os.path.join(work, name) for name in ("channel.smesh", "channel_41.msh", "channel_22.msh")]
        write_smesh(inputs[0], nodes, triangles)
        for path, version in ((inputs[1], 4.1), (inputs[2], 2.2)):
            gmsh.option.setNumber("Mesh.MshFileVersion", version)
            gmsh.write(path)
        # What intact reads from a .msh is what Gmsh wrote, to 16 digits:
        # the reference for those runs is the file read back, not memory.
        references = [(nodes, triangles)] + [read_surface_file(p) for p in inputs[1:]]
        results = []
        for path in inputs:
            volume_path = path + ".volume.msh"
            done = subprocess.run([intact, path, "-o", volume_path, "--interface-elements", "-q"])
            if done.returncode != 0:
                print("FAIL: intact-mesh %s exited %d" % (path, done.returncode))
                return 1
            results.append((path, read_back(volume_path)))
    finally:
        gmsh.finalize()
    failures = 0
    for (path, result), (ref_nodes, ref_triangles) in zip(results, references):
        print(os.path.basename(path) + ": ", end="")
        failures += check(ref_nodes, ref_triangles, *result)
    return 1 if failures else 0


def check(nodes, triangles, faces, volumes, volume):
    failures = 0
    for surface, triangle in triangles:
        key = tuple(sorted(nodes[n] for n in triangle))
        if key not in faces:
            failures += 1
            if failures <= 5:
                print("FAIL: Gmsh surface %d triangle %s is not in the output" % (surface, triangle))
        elif surface not in {tag for _, tag in faces[key]}:
            failures += 1
            if failures <= 5:
                print("FAIL: triangle %s of surface %d is in groups %s" % (triangle, surface, sorted(faces[key])))
    interfaces = {tag for groups in faces.values() for kind, tag in groups if kind == "interface"}
    if len(interfaces) != 1:
        failures += 1
        print("FAIL: interface groups %s, expected the sphere's surface alone" % sorted(interfaces))
    if len(volumes) != 2:
        failures += 1
        print("FAIL: %d physical volumes, expected 2 (channel, sphere)" % len(volumes))
    if abs(volume - 4.0) > 1e-9:
        failures += 1
        print("FAIL: the tets fill %.12g, the channel is 4" % volume)
    print("%d surface triangles from Gmsh; %d problems; %d physical volumes; interface %s; volume %.12g"
          % (len(triangles), failures, len(volumes), sorted(interfaces), volume))
    return failures


if __name__ == "__main__":
    sys.exit(main())
