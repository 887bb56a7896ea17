#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/split_edge.h>

namespace intact
{
  bool
  split_edge(TetMesh &mesh, const VertexId p, const VertexId q, const VertexId s)
  {
    std::vector<TetId> scratch;
    const TetId t = find_edge_tet(mesh, p, q, scratch);
    if (t == invalid_tet)
      return false;
    const unsigned int e = local_edge(mesh.local_index(t, p), mesh.local_index(t, q));
    if (is_edge_constrained(mesh, t, e))
      return false;
    EdgeRing ring;
    if (collect_edge_ring(mesh, t, e, ring, 256, false, false) != EdgeRingStatus::complete)
      return false; // a ghost around it, a constrained face on it, or too many tets
    std::vector<std::array<VertexId, 4>> halves;
    for (const TetId u : ring.tets)
      for (const VertexId replaced : {p, q})
        {
          auto v = mesh.tet(u);
          v[mesh.local_index(u, replaced)] = s;
          if (orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) <= 0)
            return false;
          halves.push_back(v);
        }
    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, ring.tets, outside, faces, edges);
    if (!cavity_pairs_up(mesh, halves, outside))
      return false;
    replace_cavity(mesh, ring.tets, halves, outside, faces, edges, false);
    return true;
  }
} // namespace intact
