/**
 * @file
 * Recovery of a planar patch of missing input triangles by re-meshing the
 * cavity of the tets that cross it (paper §3, before its Steiner points).
 *
 * CAD models have planar faces triangulated as fans of long thin
 * triangles.  The Delaunay tetrahedralization of their exactly coplanar
 * vertices triangulates the plane its own way, and flips cannot turn one
 * planar triangulation into the other when the rings around the crossing
 * edges are not convex.  Midpoint Steiner points on those edges then lie
 * exactly in the plane, among many coplanar neighbours, and stay locked
 * (oblong.off: 61 on one edge).
 *
 * A patch W of coplanar missing triangles whose outline edges are mesh
 * edges needs no Steiner point on the boundary at all.  No tet can cross
 * an outline edge, so the tets whose interiors meet W's interior form a
 * cavity C whose section by the plane is exactly W.  The plane cuts C into
 * an upper and a lower polyhedron, each bounded by faces of C on its side
 * and by W's triangles.  Each is re-made as a cone: from one of its own
 * vertices if one sees every other face strictly from inside, else from
 * one new interior point at the centre of the largest ball in its kernel
 * (one LP, relocation module).  If neither exists, the side grows across
 * the faces that hide a chosen target point, one tet behind each, and
 * tries again (a notch above an inner edge of W hides every apex; growing
 * fills it).  The new point is strictly inside, so it is an interior
 * Steiner point, which the rules allow; TetGen's -Y also recovers
 * facets by re-meshing the cavity of the tets that cross them.
 *
 * Tried and left out: meshing a side that no apex sees with the recovery
 * engine itself (as remesh_locked_point() does).  On the corpus it
 * recovered no patch that growth did not, and doubled the time.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace intact
{
  /// What recover_patch_by_cavity() did.
  struct PatchRecovery
  {
    enum class Status
    {
      /// Every triangle of the patch is a constrained face now.
      recovered,
      /// The mesh is unchanged; `reason` says why.
      not_recovered,
    };
    Status status = Status::not_recovered;
    std::string reason;
    /// Interior points added: 0, 1 or 2 (one per side at most).
    std::size_t new_points = 0;
    /// Disposable points the cavity swallowed: they are no longer used.
    std::vector<VertexId> removed;
    /// Tets replaced.
    std::size_t cavity_tets = 0;
  };

  /// A patch to recover: triangles of one plane, as mesh vertex ids.
  struct PatchInput
  {
    /// Three exactly coplanar points spanning the plane (an input triangle's corners).
    std::array<Point3, 3> plane;
    /// The triangles: input triangles, or the pieces of input triangles
    /// whose edges Steiner points split (their union is the same region).
    std::vector<std::array<VertexId, 3>> triangles;
    /**
     * Steiner points on the outline (on input edges at creases, Step 4).
     * They lie on the plane only up to rounding, and are counted as in it.
     * Whatever that misjudges shows in the exact checks of the new tets.
     */
    std::vector<VertexId> in_plane;
    /// Interior points that may leave the mesh if the cavity swallows them
    /// (those earlier patches added), sorted.
    std::vector<VertexId> disposable;
  };

  /**
   * Makes every triangle of @p patch a constrained face, with its edges
   * constrained, by re-meshing the tets that cross the patch, as described
   * above.  Nothing changes unless every outline edge of the patch is a
   * mesh edge, no constrained face or edge and no vertex would be lost,
   * and every new tet is positive (exact) with gamma >= @p min_gamma.
   */
  PatchRecovery
  recover_patch_by_cavity(TetMesh &mesh, const PatchInput &patch, FeasibleRegionSolver &solver,
                          double min_gamma = 1e-10);
} // namespace intact
