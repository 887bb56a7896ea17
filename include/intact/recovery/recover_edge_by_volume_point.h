/**
 * @file
 * Recovering a missing edge with one Steiner point inside the volume, then
 * flips (Step 3, beyond the paper).
 *
 * The paper puts every Steiner point of Step 4 on the missing constraint
 * and suppresses it afterwards (§3); where flips leave an edge missing
 * between nearly touching parts of the surface, those points tend to lock.
 * TetGen's -Y mode first tries a point in the volume near the segment,
 * which leaves nothing to suppress: an interior point may stay.  This is
 * that idea on our mesh, with the journal to take back a point that did
 * not help.
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/mesh/tet_mesh.h>

#include <array>
#include <vector>

namespace intact
{
  /// How hard recover_edge_by_volume_point() searches.
  struct VolumePointLimits
  {
    /// Tets crossed by the segment, counted from each end, whose centroids are tried.
    unsigned int tets_per_end = 3;
    /// Flips per recovery attempt after a point is inserted.
    unsigned int max_flips = 24;
    /// recover_edge_by_flips()'s eligibility.
    bool flip_eligibility = true;
  };

  /// What recover_edge_by_volume_point() did.
  struct VolumePointRecovery
  {
    bool recovered = false;
    /// Points tried (each inserted, then taken back if the edge stayed missing).
    unsigned int tries = 0;
    /// The point kept, if recovered.
    VertexId point = invalid_vertex;
  };

  /**
   * Tries to make segment @p u - @p v an edge of @p mesh by inserting one
   * vertex at the centroid of a tet the segment crosses near either end
   * (constrained Delaunay insertion: recovered constraints survive), then
   * recover_edge_by_flips().  A point that does not bring the edge is taken
   * back (TetMesh's journal), so on failure the mesh is unchanged.
   *
   * A candidate lies strictly inside its tet (exact orientations), hence on
   * no face of the mesh, and it is refused if it lies on one of
   * @p forbidden, the input triangles not yet in the mesh: the point must be
   * a volume point, never a boundary Steiner point.
   *
   * @pre the mesh is valid and closed by ghosts; u, v are used vertices.
   */
  VolumePointRecovery
  recover_edge_by_volume_point(TetMesh &mesh, VertexId u, VertexId v,
                               const std::vector<std::array<Point3, 3>> &forbidden, InsertWorkspace &workspace,
                               const VolumePointLimits &limits = {});
} // namespace intact
