// The Gmsh component from the installed package alone: a tagged cube
// written as .msh is read back through intact::read_gmsh_surface().
#include <intact/gmsh/read_gmsh_surface.h>
#include <intact/mesh_surface.h>
#include <intact/io/write_msh.h>

#include <cstdio>
#include <string>

int
main(int argc, char **argv)
{
  intact::SurfaceMesh cube;
  for (int i = 0; i < 8; ++i)
    cube.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  cube.tags.assign(12, 10);
  cube.tag_names[10] = "walls";
  const intact::MeshResult r = intact::mesh_surface(cube);
  if (r.status != intact::MeshStatus::success)
    return 1;
  const std::string path = std::string(argc > 1 ? argv[1] : ".") + "/cube.msh";
  intact::write_volume_mesh(path, r.mesh, r.surface);
  const intact::SurfaceMesh back = intact::read_gmsh_surface(path);
  const bool ok = back.triangles.size() == 12 && back.tag_names.at(10) == "walls" && back.tags.front() == 10;
  std::printf("%zu triangles read back, tag %d \"%s\"\n", back.triangles.size(), back.tags.front(),
              back.tag_names.at(10).c_str());
  return ok ? 0 : 1;
}
