/**
 * @file
 * A direct search for one free vertex that raises the worst dihedral angle
 * of its star (the paper's Step 8 objective, the optimisation-based
 * smoothing of issue 6), for the last step of the optimisation
 * (raise_worst_tets()).  The smoothing's two tries, the
 * centroid and the Chebyshev centre, aim at the middle of the star; a tet
 * on a needle input triangle wants its apex at one particular place
 * instead (triceratops.off, doc/quality.md, session 19).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Moves the free vertex @p v to raise the worst dihedral angle of its
   * star.  First a compass search: steps along the 26 directions of the
   * cube's faces, edges and corners, the best of them taken while one beats
   * the star's worst angle, the step halved when none does, from a quarter
   * of v's shortest edge down to 1/4096 of it.  Then steepest ascent: the
   * star's angles within 5% of its worst are the active ones, and the
   * least-norm point of the convex hull of their gradients (by central
   * differences) is the direction that raises them all fastest; the
   * longest of a quarter of the shortest edge and its halvings that raises
   * the worst angle is taken.  Each search makes at most @p max_steps
   * steps.  Every accepted position keeps every tet strictly positive under
   * exact orient3d.  Nothing moves when v has a ghost in its star.
   * @p scratch holds the star.
   *
   * @return whether the vertex moved; if so, its star's worst angle rose.
   */
  bool
  climb_vertex(TetMesh &mesh, VertexId v, std::vector<TetId> &scratch, unsigned int max_steps = 48);
} // namespace intact
