/**
 * @file
 * Relocation of a trapped free vertex into a larger cavity than its star
 * (paper Step 8, beyond smoothing).
 *
 * Smoothing moves a vertex inside the region that sees its own star.  A
 * vertex that an earlier insertion put just above a boundary face can have
 * a star whose region holds no good position (helmet.off: 0.375 degrees
 * after smoothing), and its star grown by a layer of neighbours may not do
 * better either (there, no cone over it could beat 0.54 degrees).  The
 * star opened at its sharpest edges, re-meshed as one cone from the
 * vertex, has room (2.26 degrees, doc/quality.md).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <vector>

namespace intact
{
  /**
   * Moves free vertex @p v to the centre of the largest ball in the region
   * that sees the boundary of a cavity (best_cavity_point()), and makes it
   * the apex of that cavity (insert_in_cavity() with a moved vertex), if
   * the new tets' worst dihedral angle beats the cavity's.  The cavity is
   * v's star, opened at its sharpest boundary edge by that edge's whole
   * star until cone_dihedral_bound() allows a better cone (at most 6
   * times, 96 tets).  Nothing changes otherwise.  @return whether @p v
   * moved.
   */
  bool
  relocate_in_cavity(TetMesh &mesh, VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch);
} // namespace intact
