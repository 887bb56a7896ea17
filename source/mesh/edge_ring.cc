#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>

namespace intact
{
  EdgeRingStatus
  collect_edge_ring(const TetMesh &mesh, const TetId t, const unsigned int edge, EdgeRing &ring,
                    const unsigned int max_tets, const bool allow_constrained, const bool allow_ghosts)
  {
    ring.u = mesh.vertex(t, tet_numbering::edge_vertex[edge][0]);
    ring.v = mesh.vertex(t, tet_numbering::edge_vertex[edge][1]);
    ring.tets.clear();
    ring.ring.clear();
    TetId current = t;
    VertexId came_from = invalid_vertex;
    do
      {
        if (!allow_ghosts && mesh.is_ghost(current))
          return EdgeRingStatus::ghost;
        if (ring.tets.size() == max_tets)
          return EdgeRingStatus::too_long;
        const unsigned int pu = mesh.local_index(current, ring.u), pv = mesh.local_index(current, ring.v);
        if (!allow_constrained && is_edge_constrained(mesh, current, local_edge(pu, pv)))
          return EdgeRingStatus::constrained;
        ring.tets.push_back(current);
        // Each tet is (u, v, x, y), entered through face uvx (x shared with
        // the previous tet) and left through face uvy, opposite x.
        VertexId others[2];
        unsigned int n = 0;
        for (unsigned int i = 0; i < 4; ++i)
          if (i != pu && i != pv)
            others[n++] = mesh.vertex(current, i);
        const VertexId entered = came_from == invalid_vertex ? others[0] : came_from;
        const VertexId next = entered == others[0] ? others[1] : others[0];
        const unsigned int f = mesh.local_index(current, entered);
        if (!allow_constrained && is_face_constrained(mesh, make_face(current, f)))
          return EdgeRingStatus::constrained;
        ring.ring.push_back(next);
        came_from = next;
        current = tet_of(mesh.neighbor(current, f));
      }
    while (current != t);
    return EdgeRingStatus::complete;
  }
} // namespace intact
