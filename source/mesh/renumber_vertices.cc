#include <intact/mesh/renumber_vertices.h>

#include "base/assert.h"

namespace intact
{
  void
  renumber_vertices(TetMesh &mesh, const std::vector<VertexId> &new_id)
  {
    const std::size_t n = mesh.n_vertices();
    AssertDimension(new_id.size(), n);
    std::vector<TetId> incident(n, invalid_tet);
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t))
        for (unsigned int i = 0; i < 4; ++i)
          {
            const VertexId v = mesh.vertex(t, i);
            if (v != infinite_vertex)
              {
                mesh.set_vertex(t, i, new_id[v]);
                incident[new_id[v]] = t;
              }
          }
    std::vector<Point3> points(n);
    for (std::size_t v = 0; v < n; ++v)
      points[new_id[v]] = mesh.point(static_cast<VertexId>(v));
    mesh.replace_vertex_arrays(std::move(points), std::move(incident));
  }
} // namespace intact
