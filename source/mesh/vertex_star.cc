#include <intact/mesh/vertex_star.h>

#include "base/assert.h"

namespace intact
{
  void
  collect_vertex_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star)
  {
    const TetId start = mesh.vertex_tet(v);
    Assert(start != invalid_tet, dealii::ExcMessage("vertex is unused"));
    const std::size_t first = star.size();
    star.push_back(start);
    mesh.set_flags(start, mesh.flags(start) | TetMesh::mark_a);
    for (std::size_t i = first; i < star.size(); ++i)
      {
        const TetId t = star[i];
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (mesh.vertex(t, f) == v)
              continue; // the face opposite v does not contain it
            const TetId u = tet_of(mesh.neighbor(t, f));
            if (mesh.flags(u) & TetMesh::mark_a)
              continue;
            mesh.set_flags(u, mesh.flags(u) | TetMesh::mark_a);
            star.push_back(u);
          }
      }
    for (std::size_t i = first; i < star.size(); ++i)
      mesh.set_flags(star[i], mesh.flags(star[i]) & ~TetMesh::mark_a);
  }

  void
  relabel_vertex(TetMesh &mesh, const VertexId from, const VertexId to)
  {
    Assert(mesh.vertex_tet(to) == invalid_tet, dealii::ExcMessage("target vertex is in use"));
    Assert(mesh.point(from) == mesh.point(to), dealii::ExcMessage("relabelling must keep the geometry"));
    std::vector<TetId> star;
    collect_vertex_star(mesh, from, star);
    for (const TetId t : star)
      for (unsigned int i = 0; i < 4; ++i)
        if (mesh.vertex(t, i) == from)
          mesh.set_vertex(t, i, to);
    mesh.set_vertex_tet(to, mesh.vertex_tet(from));
    mesh.set_vertex_tet(from, invalid_tet);
  }
} // namespace intact
