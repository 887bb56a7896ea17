#include <intact/mesh/edge_ring.h>
#include <intact/recovery/flip_32.h>
#include <intact/recovery/remove_edge.h>

namespace intact
{
  Flip32Result
  flip_32(TetMesh &mesh, const TetId t, const unsigned int edge)
  {
    // The 3-2 flip is edge removal on a ring of three: its one triangulation.
    const EdgeRemovalResult r = remove_edge(mesh, t, edge, -1.0, 3);
    if (r.status != FlipStatus::done)
      return {r.status};
    return {FlipStatus::done, {r.tets[0], r.tets[1]}};
  }
} // namespace intact
