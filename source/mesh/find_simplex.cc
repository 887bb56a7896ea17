#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>

#include "mesh/star_search.h"

namespace intact
{
  namespace
  {
    /// The first tet of @p v's star, in collect_vertex_star()'s order, for
    /// which @p wanted holds, or invalid_tet; @p star is scratch.
    template <typename Wanted>
    TetId
    first_in_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star, const Wanted &wanted)
    {
      star.clear();
      return internal::search_vertex_star(mesh, v, star, wanted);
    }
  } // namespace

  TetId
  find_edge_tet(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch,
                const bool real_only)
  {
    return first_in_star(mesh, u, scratch,
                         [&](const TetId t) { return mesh.has_vertex(t, v) && !(real_only && mesh.is_ghost(t)); });
  }

  FaceRef
  find_face(TetMesh &mesh, const VertexId a, const VertexId b, const VertexId c, std::vector<TetId> &scratch)
  {
    const TetId t =
      first_in_star(mesh, a, scratch, [&](const TetId t) { return mesh.has_vertex(t, b) && mesh.has_vertex(t, c); });
    if (t != invalid_tet)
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
    // The tets around u-v are its ring: one found in u's star, the rest by rotation.
    const TetId first = find_edge_tet(mesh, u, v, scratch);
    if (first == invalid_tet)
      return false;
    walk_edge_ring(mesh, first, u, v, [&](const TetId t) {
      mesh.set_flags(t, mesh.flags(t) | (TetMesh::constrained_edge_0
                                         << local_edge(mesh.local_index(t, u), mesh.local_index(t, v))));
      return true;
    });
    return true;
  }
} // namespace intact
