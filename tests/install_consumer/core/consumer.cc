// Builds against the installed headers and library alone: a Delaunay
// tetrahedralization of the corners of a cube plus its centre, checked;
// then mesh_surface() on the cube, written as .msh and read back through
// read_surface(), which opens the installed Gmsh reader beside libintact.
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/io/read_surface.h>
#include <intact/io/write_msh.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh_surface.h>

#include <cstdio>
#include <string>

namespace
{
  bool
  mesh_and_read_back(const std::string &dir)
  {
    intact::SurfaceMesh cube;
    for (int i = 0; i < 8; ++i)
      cube.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    cube.tags.assign(12, 3);
    const intact::MeshResult r = intact::mesh_surface(cube);
    if (r.status != intact::MeshStatus::success)
      return false;
    intact::write_volume_mesh(dir + "/core_cube.msh", r.mesh, r.surface);
    const intact::SurfaceMesh back = intact::read_surface(dir + "/core_cube.msh");
    std::printf("mesh_surface: %zu tets; read back %zu triangles of tag %d\n", r.mesh.tets.size(),
                back.triangles.size(), back.tags.front());
    return back.triangles.size() == 12 && back.tags.front() == 3;
  }
} // namespace

int
main(int argc, char **argv)
{
  std::vector<intact::Point3> points;
  for (int i = 0; i < 8; ++i)
    points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  points.push_back({0.5, 0.5, 0.5});
  const intact::DelaunayResult d = intact::delaunay_tetrahedralize(points);
  const intact::ValidityReport r = intact::check_validity(d.mesh, {.delaunay = true, .convex_hull = true});
  std::printf("%s\n", r.summary().c_str());
  if (!r.valid() || r.n_real_tets != 12)
    return 1;
  return mesh_and_read_back(argc > 1 ? argv[1] : ".") ? 0 : 1;
}
