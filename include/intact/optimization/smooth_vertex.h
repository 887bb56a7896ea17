/**
 * @file
 * Smoothing of one interior vertex (the paper's §4.3 smart Laplacian, used
 * here for quality rather than for validity).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <vector>

namespace intact
{
  /**
   * Moves vertex @p v toward the centroid of its star's vertices if that
   * strictly raises the worst dihedral angle of the star and keeps every
   * tet strictly positive (exact orient3d).  When the centroid does not
   * help (a non-convex star, the paper's Fig. 12, or a Steiner point that
   * the boundary recovery left just off a face) the LP relocation of §4.4
   * tries the centre of the largest ball in the star's feasible region.  A vertex with a ghost in its
   * star (on the hull) is never moved; the caller keeps boundary vertices
   * out.  @p scratch holds the star.
   *
   * @return whether the vertex moved.
   */
  bool
  smooth_vertex(TetMesh &mesh, VertexId v, std::vector<TetId> &scratch, FeasibleRegionSolver &solver);
} // namespace intact
