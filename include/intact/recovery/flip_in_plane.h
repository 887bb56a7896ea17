/**
 * @file
 * The 2D flip of an edge that lies in a plane of mesh faces, made possible
 * in 3D by at most one new interior point on each side of the plane.
 *
 * A missing input edge u-v inside a flat CAD face is crossed only by edges
 * of that plane (recover_edge_in_plane()).  In 2D one of them always has a
 * strictly convex quadrilateral and can be flipped (Lawson; Sloan's edge
 * insertion).  In 3D that flip is the removal of the crossing edge c-d,
 * and it also needs the ring of tets around c-d above and below the plane
 * to be re-triangulable, which fans of long CAD triangles rarely allow:
 * recover_edge_in_plane() is then stuck, and the old route put midpoint
 * Steiner points on the plane's edges (paper §3), where they lock
 * (oblong.off: 525 locked points).
 *
 * Each half of the star of c-d (the tets around it on one side of the
 * plane) is star-shaped from every point near the middle of c-d: every
 * tet (c, d, r_i, r_i+1) stays positive when c or d moves along the edge.
 * So the half can be made again as a cone over its outer faces and the two
 * flipped in-plane triangles p-q-c and q-p-d: from one of its own ring
 * vertices if one sees everything, else from a new point at the centre of
 * the largest ball in its kernel (one LP, relocation module).  The new
 * points are strictly off the plane, so they are interior Steiner points,
 * which the rules allow, and those on the exterior side leave with
 * the exterior (Step 9).  TetGen 1.6 recovers segments the same way, with
 * "Steiner points in volume" near the segment (`../shared/notes/peers.md`).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <functional>
#include <string>

namespace intact
{
  /// What flip_in_plane() did.
  struct PlaneFlip
  {
    /// Edge c-d is gone and p-q (its in-plane ring vertices) is an edge.
    bool done = false;
    /// New interior points: 0, 1 or 2.
    unsigned int new_points = 0;
    /// Why not, when not done.
    std::string reason;
  };

  /**
   * Replaces edge @p c - @p d, which must have exactly two ring vertices p
   * and q in the plane of c, d and @p in_plane, by edge p-q, re-making each side's
   * half of the star as a cone (above).  Nothing changes unless every new
   * tet is positive (exact orient3d) with gamma >= @p min_gamma, and no
   * constrained edge or face is around c-d.  New points are made only if
   * @p new_points and @p solver (for the LP) are given; otherwise each
   * half needs a ring vertex that sees all of it, and where a vertex is
   * kept from that only by flat tets (four points in one plane, as
   * structured grids make them), the edges that make them flat are
   * flipped first, in their own planes; those flips are undone if the flip
   * of c-d still fails.  If @p accept is given, the flip is made only if
   * accept(p, q) holds.
   */
  PlaneFlip
  flip_in_plane(TetMesh &mesh, VertexId c, VertexId d, const Point3 &in_plane, FeasibleRegionSolver *solver,
                bool new_points, const std::function<bool(VertexId, VertexId)> &accept = {},
                double min_gamma = 1e-10);
} // namespace intact
