#include <intact/mesh/constraints.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/find_missing_constraints.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    bool
    has(const TetMesh &mesh, const TetId t, const VertexId v)
    {
      for (unsigned int i = 0; i < 4; ++i)
        if (mesh.vertex(t, i) == v)
          return true;
      return false;
    }

    unsigned int
    position(const TetMesh &mesh, const TetId t, const VertexId v)
    {
      unsigned int i = 0;
      while (mesh.vertex(t, i) != v)
        ++i;
      return i;
    }
  } // namespace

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
    for (std::size_t i = 0; i < edges.size();)
      {
        const VertexId u = edges[i][0];
        Assert(mesh.vertex_tet(u) != invalid_tet, dealii::ExcMessage("surface vertex unused by the mesh"));
        star.clear();
        collect_vertex_star(mesh, u, star);
        for (; i < edges.size() && edges[i][0] == u; ++i)
          {
            const VertexId v = edges[i][1];
            bool present = false;
            for (const TetId t : star)
              if (has(mesh, t, v))
                {
                  present = true;
                  if (mark)
                    mesh.set_flags(t, mesh.flags(t) | (TetMesh::constrained_edge_0
                                                       << local_edge(position(mesh, t, u), position(mesh, t, v))));
                }
            if (!present)
              result.missing_edges.push_back(edges[i]);
          }
      }

    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &tri = surface.triangles[k];
        star.clear();
        collect_vertex_star(mesh, tri[0], star);
        FaceRef face = invalid_face;
        for (const TetId t : star)
          if (has(mesh, t, tri[1]) && has(mesh, t, tri[2]))
            {
              // The face is opposite the tet's fourth vertex.
              for (unsigned int f = 0; f < 4; ++f)
                if (mesh.vertex(t, f) != tri[0] && mesh.vertex(t, f) != tri[1] && mesh.vertex(t, f) != tri[2])
                  face = make_face(t, f);
              break;
            }
        if (face == invalid_face)
          result.missing_triangles.push_back(k);
        else if (mark)
          set_face_constrained(mesh, face);
      }
    return result;
  }
} // namespace intact
