#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>

namespace intact
{
  TetId
  find_edge_tet(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch,
                const bool real_only)
  {
    scratch.clear();
    collect_vertex_star(mesh, u, scratch);
    for (const TetId t : scratch)
      if (mesh.has_vertex(t, v) && !(real_only && mesh.is_ghost(t)))
        return t;
    return invalid_tet;
  }

  FaceRef
  find_face(TetMesh &mesh, const VertexId a, const VertexId b, const VertexId c, std::vector<TetId> &scratch)
  {
    scratch.clear();
    collect_vertex_star(mesh, a, scratch);
    for (const TetId t : scratch)
      if (mesh.has_vertex(t, b) && mesh.has_vertex(t, c))
        for (unsigned int f = 0; f < 4; ++f)
          if (const VertexId w = mesh.vertex(t, f); w != a && w != b && w != c)
            return make_face(t, f);
    return invalid_face;
  }

  std::vector<VertexId>
  vertices_around_edge(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch)
  {
    const TetId t = find_edge_tet(mesh, u, v, scratch);
    if (t == invalid_tet)
      return {};
    EdgeRing ring;
    collect_edge_ring(mesh, t, local_edge(mesh.local_index(t, u), mesh.local_index(t, v)), ring, 4096, true, true);
    return ring.ring;
  }

  bool
  mark_edge_constrained(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch)
  {
    scratch.clear();
    collect_vertex_star(mesh, u, scratch);
    bool present = false;
    for (const TetId t : scratch)
      if (mesh.has_vertex(t, v))
        {
          present = true;
          mesh.set_flags(t, mesh.flags(t) | (TetMesh::constrained_edge_0
                                             << local_edge(mesh.local_index(t, u), mesh.local_index(t, v))));
        }
    return present;
  }
} // namespace intact
