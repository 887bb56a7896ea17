#include <intact/base/exceptions.h>
#include <intact/dealii/mesh_from_triangulation.h>
#include <intact/geometry/predicates.h>

#include <deal.II/grid/reference_cell.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

namespace intact
{
  VolumeMesh
  mesh_from_triangulation(const dealii::Triangulation<3> &tria)
  {
    VolumeMesh volume;
    for (const dealii::Point<3> &p : tria.get_vertices())
      volume.points.push_back({p[0], p[1], p[2]});
    for (const auto &cell : tria.active_cell_iterators())
      {
        if (cell->reference_cell() != dealii::ReferenceCells::Tetrahedron)
          throw Error("cell " + std::to_string(cell->active_cell_index()) + " is not a tetrahedron");
        std::array<VertexId, 4> t;
        for (unsigned int j = 0; j < 4; ++j)
          t[j] = static_cast<VertexId>(cell->vertex_index(j));
        const auto &p = volume.points;
        if (orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0)
          throw Error("cell " + std::to_string(cell->active_cell_index()) + " at " + to_string(p[t[0]]) +
                      " is not strictly positive");
        volume.tets.push_back(t);
        volume.regions.push_back(static_cast<int>(cell->material_id()));
      }
    return volume;
  }
} // namespace intact
