// The deal.II hand-off from the installed package alone: one positive tet
// becomes a deal.II triangulation of one cell with the right volume.
#include <intact/dealii/triangulation_from_mesh.h>

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <cmath>
#include <cstdio>

int
main()
{
  intact::VolumeMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.tets = {{0, 1, 2, 3}};
  mesh.regions = {3};
  intact::SurfaceMesh surface;
  surface.points = mesh.points;
  surface.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  surface.tags = {1, 1, 1, 2};
  dealii::Triangulation<3> tria;
  intact::triangulation_from_mesh(mesh, surface, tria);
  const auto cell = tria.begin_active();
  std::printf("cells %u, volume %g, material %d\n", tria.n_active_cells(), cell->measure(), int(cell->material_id()));
  return tria.n_active_cells() == 1 && std::abs(cell->measure() - 1.0 / 6) < 1e-15 && cell->material_id() == 3 ? 0 : 1;
}
