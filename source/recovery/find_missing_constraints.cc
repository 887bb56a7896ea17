#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/find_missing_constraints.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>

namespace intact
{
  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface, const bool mark)
  {
    MissingConstraints result;
    result.n_triangles = surface.triangles.size();

    // Input edges, grouped by their smaller vertex.
    std::vector<std::array<VertexId, 2>> edges;
    for (const auto &t : surface.triangles)
      for (unsigned int i = 0; i < 3; ++i)
        edges.push_back({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    result.n_edges = edges.size();

    std::vector<TetId> star;
    for (const auto &e : edges)
      {
        Assert(mesh.vertex_tet(e[0]) != invalid_tet, dealii::ExcMessage("surface vertex unused by the mesh"));
        const bool present = mark ? mark_edge_constrained(mesh, e[0], e[1], star)
                                  : find_edge_tet(mesh, e[0], e[1], star) != invalid_tet;
        if (!present)
          result.missing_edges.push_back(e);
      }
    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &tri = surface.triangles[k];
        const FaceRef face = find_face(mesh, tri[0], tri[1], tri[2], star);
        if (face == invalid_face)
          result.missing_triangles.push_back(k);
        else if (mark)
          set_face_constrained(mesh, face);
      }
    return result;
  }
} // namespace intact
