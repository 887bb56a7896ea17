#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/recovery/flip_32.h>
#include <intact/recovery/relink_cavity.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    unsigned int
    position(const TetMesh &mesh, const TetId t, const VertexId v)
    {
      unsigned int i = 0;
      while (mesh.vertex(t, i) != v)
        ++i;
      return i;
    }
  } // namespace

  Flip32Result
  flip_32(TetMesh &mesh, const TetId t, const unsigned int edge)
  {
    const VertexId u = mesh.vertex(t, tet_numbering::edge_vertex[edge][0]);
    const VertexId v = mesh.vertex(t, tet_numbering::edge_vertex[edge][1]);
    // Walk around edge uv: from a tet, cross the face that contains u and v
    // and not the ring vertex we arrived from.
    std::vector<TetId> ring_tets;
    std::vector<VertexId> ring;
    TetId current = t;
    VertexId came_from = invalid_vertex;
    for (unsigned int step = 0; step < 64; ++step)
      {
        if (mesh.is_ghost(current))
          return {FlipStatus::ghost};
        if (is_edge_constrained(mesh, current, local_edge(position(mesh, current, u), position(mesh, current, v))))
          return {FlipStatus::constrained};
        ring_tets.push_back(current);
        // Around uv each tet is (u, v, x, y), entered through face uvx (x is
        // the ring vertex shared with the previous tet) and left through face
        // uvy, the face opposite x; y is the next shared ring vertex.
        VertexId others[2];
        unsigned int n = 0;
        for (unsigned int i = 0; i < 4; ++i)
          if (mesh.vertex(current, i) != u && mesh.vertex(current, i) != v)
            others[n++] = mesh.vertex(current, i);
        const VertexId entered = came_from == invalid_vertex ? others[0] : came_from;
        const VertexId next = entered == others[0] ? others[1] : others[0];
        const unsigned int f = position(mesh, current, entered);
        if (is_face_constrained(mesh, make_face(current, f)))
          return {FlipStatus::constrained};
        ring.push_back(next);
        came_from = next;
        current = tet_of(mesh.neighbor(current, f));
        if (current == t)
          break;
      }
    if (current != t || ring_tets.size() != 3)
      return {FlipStatus::wrong_configuration};

    const Point3 &pu = mesh.point(u), &pv = mesh.point(v);
    std::array<VertexId, 4> top{ring[0], ring[1], ring[2], u}, bottom{ring[0], ring[2], ring[1], v};
    if (orient3d(mesh.point(ring[0]), mesh.point(ring[1]), mesh.point(ring[2]), pu) < 0)
      {
        std::swap(top[1], top[2]);
        std::swap(bottom[1], bottom[2]);
      }
    if (orient3d(mesh.point(top[0]), mesh.point(top[1]), mesh.point(top[2]), pu) <= 0 ||
        orient3d(mesh.point(bottom[0]), mesh.point(bottom[1]), mesh.point(bottom[2]), pv) <= 0)
      return {FlipStatus::not_convex};

    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, ring_tets, outside, faces, edges);
    Flip32Result result{FlipStatus::done};
    result.tets = {ring_tets[0], ring_tets[1]};
    mesh.set_vertices(result.tets[0], top);
    mesh.set_vertices(result.tets[1], bottom);
    mesh.set_flags(result.tets[0], 0);
    mesh.set_flags(result.tets[1], 0);
    mesh.delete_tet(ring_tets[2]);
    relink_cavity(mesh, {result.tets[0], result.tets[1]}, outside, faces, edges);
    return result;
  }
} // namespace intact
