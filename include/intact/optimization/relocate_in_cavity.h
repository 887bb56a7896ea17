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
   * times, 96 tets).  Nothing changes otherwise.
   *
   * With @p climb, v goes to the centre for the first cavity a cone could
   * beat (v's own star, if one could there), whatever its cone's worst
   * angle, then climbs (climb_vertex(), up to 8 times): a new start for
   * the climb, from the middle of the room.  The move is kept if v's new
   * star beats the cavity's worst angle, else the journal takes it back.
   * For the last step on the worst tet (raise_worst_tets()), where a
   * vertex that no climb in its own star can help may have a better peak
   * from another start (dragknob.off, doc/quality.md, session 20).
   *
   * @return whether @p v moved.
   */
  bool
  relocate_in_cavity(TetMesh &mesh, VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch,
                     bool climb = false);
} // namespace intact
