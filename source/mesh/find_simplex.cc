#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>

#include "base/assert.h"

namespace intact
{
  namespace
  {
    /**
     * The first tet, in the order collect_vertex_star() lists them, of
     * @p v's star for which @p wanted holds, or invalid_tet.  The
     * traversal stops there: an edge or a face is found after half a star
     * on average, and these searches run for every input edge and triangle
     * at several steps of the recovery.  Uses mark_a and clears it again.
     */
    template <typename Wanted>
    TetId
    first_in_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star, const Wanted &wanted)
    {
      star.clear();
      const TetId start = mesh.vertex_tet(v);
      Assert(start != invalid_tet, dealii::ExcMessage("vertex is unused"));
      star.push_back(start);
      mesh.set_flags(start, mesh.flags(start) | TetMesh::mark_a);
      TetId found = invalid_tet;
      for (std::size_t i = 0; i < star.size() && found == invalid_tet; ++i)
        {
          const TetId t = star[i];
          if (wanted(t))
            {
              found = t;
              break;
            }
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
      for (const TetId t : star)
        mesh.set_flags(t, mesh.flags(t) & ~TetMesh::mark_a);
      return found;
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
