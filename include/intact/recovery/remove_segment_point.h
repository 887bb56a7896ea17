/**
 * @file
 * Removing a Steiner point from a split input edge before the facets are
 * recovered, so that the edge comes back whole (beyond the paper, whose
 * Steps 5-6 suppress edge points only once the facets are in).  While only
 * edges are constraints, a point's star holds no subface and the point
 * can often leave the mesh by flips alone: TetGen -pY recovers
 * cgal/cheese.off so, removing its 9 segment points before its facets
 * (doc/recovery.md, session 17).
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/mesh/tet_mesh.h>

#include <array>
#include <vector>

namespace intact
{
  /**
   * Removes vertex @p s, which splits an input edge into the constrained
   * subsegments @p u - s and s - @p v, from the mesh, and leaves u-v a
   * constrained edge; false, with the mesh as it was bit for bit (TetMesh's
   * journal), if it cannot.  In this order:
   *
   * 1. remove_vertex_by_flips() onto u or v: the cone from an end of the
   *    edge makes u-v an edge at once.
   * 2. Else remove_vertex_by_flips() onto any neighbour, then u-v is
   *    recovered again as a missing edge: by flips (recover_edge_by_flips()
   *    with flip eligibility and depth 2), else, with @p workspace, by
   *    one interior point beside it (recover_edge_by_volume_point()), which
   *    is returned in @p volume_point.  This is TetGen's way: a removed
   *    segment point leaves its segment to be recovered once more.
   *
   * The edge removals of both make no edge through one of @p missing (the
   * input triangles still to recover), which facet recovery would have to
   * take away again, and a volume point lies on none of them.  Only the
   * subsegments may be constrained at s: a subface at s (a planar
   * patch's) keeps it.
   */
  bool
  remove_segment_point(TetMesh &mesh, VertexId s, VertexId u, VertexId v,
                       const std::vector<std::array<Point3, 3>> &missing, InsertWorkspace *workspace,
                       VertexId &volume_point);
} // namespace intact
