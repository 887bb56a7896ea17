#include <intact/base/exceptions.h>
#include <intact/dealii/triangulation_from_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <deal.II/grid/reference_cell.h>
#include <deal.II/grid/tria_description.h>

#include <unordered_map>

namespace intact
{
  void
  triangulation_from_mesh(const VolumeMesh &volume, const SurfaceMesh &surface, dealii::Triangulation<3> &tria)
  {
    std::vector<dealii::Point<3>> vertices;
    vertices.reserve(volume.points.size());
    for (const Point3 &p : volume.points)
      vertices.emplace_back(p[0], p[1], p[2]);
    std::vector<dealii::CellData<3>> cells;
    cells.reserve(volume.tets.size());
    std::unordered_map<FaceKey, int, FaceKeyHash> sides; // tets on each face of an input triangle
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        sides[make_face_key(t[0], t[1], t[2])] = 0;
      }
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      {
        const auto &t = volume.tets[i];
        dealii::CellData<3> cell(4); // a tetrahedron, not the default hexahedron
        for (unsigned int j = 0; j < 4; ++j)
          cell.vertices[j] = t[j];
        if (volume.regions[i] < 0 ||
            static_cast<long long>(volume.regions[i]) >= static_cast<long long>(dealii::numbers::invalid_material_id))
          throw Error("tet " + std::to_string(i) + " has region " + std::to_string(volume.regions[i]) +
                      ", which is no deal.II material id");
        cell.material_id = static_cast<dealii::types::material_id>(volume.regions[i]);
        cells.push_back(cell);
        for (unsigned int f = 0; f < 4; ++f)
          if (const auto it = sides.find(make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4]));
              it != sides.end())
            ++it->second;
      }
    dealii::SubCellData boundary;
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        // An interface triangle (a tet on each side) must not get a
        // boundary id: deal.II 9.4 throws for internal faces.
        if (sides.at(make_face_key(t[0], t[1], t[2])) != 1)
          continue;
        const int tag = surface.tags.empty() ? 0 : surface.tags[k];
        if (tag < 0 ||
            static_cast<long long>(tag) >= static_cast<long long>(dealii::numbers::internal_face_boundary_id))
          throw Error("input triangle " + std::to_string(k) + " has tag " + std::to_string(tag) +
                      ", which is no deal.II boundary id (it must not be negative)");
        dealii::CellData<2> face(3);
        for (unsigned int j = 0; j < 3; ++j)
          face.vertices[j] = t[j];
        face.boundary_id = static_cast<dealii::types::boundary_id>(tag);
        boundary.boundary_quads.push_back(face);
      }
    tria.create_triangulation(vertices, cells, boundary);
  }
} // namespace intact
