/**
 * @file
 * Recovery of a missing edge that lies in a plane of mesh vertices, the
 * everyday case of CAD models (flat sides split into fans of long
 * triangles, planar quads of extrusions): the edge is crossed only by
 * edges in that plane, as in 2D, and one of them can always be flipped in
 * 2D; in 3D the flip is the edge removal of the crossing edge (the 4-4 flip
 * when two tets lie on each side of the plane).  recover_edge_by_flips()
 * only tries the crossing next to the edge's first end; here every crossing
 * along the edge is tried (paper §2: "local element swaps").
 */
#pragma once

#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/relocation/feasible_region.h>

namespace intact
{
  /**
   * Traces segment u-v through the faces of its plane and removes crossing
   * edges until u-v is an edge, then marks it constrained.  Returns
   * recovered, or stuck (no crossing edge can be removed), or blocked when
   * the segment is not crossed in a plane of mesh faces only (it passes
   * through a vertex, or leaves the plane's faces).
   *
   * With @p solver, when no crossing edge can be removed as it is, the
   * first one that flip_in_plane() can flip is flipped with up to two new
   * interior points, and the tracing goes on; and where an edge pierces the
   * plane along the segment (it is then not made of faces there), that
   * edge is removed first.  @p in_plane, a third point of the plane, finds
   * the piercing edges at u itself.  Without a solver, the mesh keeps its
   * points and the plane must be made of faces.
   */
  EdgeRecovery
  recover_edge_in_plane(TetMesh &mesh, VertexId u, VertexId v, unsigned int max_flips = 256,
                        FeasibleRegionSolver *solver = nullptr, const Point3 *in_plane = nullptr);
} // namespace intact
