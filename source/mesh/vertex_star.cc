#include <intact/mesh/vertex_star.h>

#include "mesh/star_search.h"

#include "base/assert.h"

namespace intact
{
  void
  collect_vertex_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star)
  {
    internal::search_vertex_star(mesh, v, star, [](TetId) { return false; });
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
