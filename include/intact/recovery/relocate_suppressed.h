/**
 * @file
 * Opening the flat tets of suppressed Steiner points (Algorithm 1, Steps 6
 * and 8; paper §4): each point is moved into the interior, by smart
 * Laplacian first and the LP feasible region second, in rounds: a point
 * that is locked (§3 definition: no direction keeps all its tets
 * non-negative) waits until its neighbours have moved.
 */
#pragma once

#include <intact/recovery/boundary_constraints.h>
#include <intact/relocation/relocate_point.h>

#include <vector>

namespace intact
{
  /// The star of vertex v as the relocation module sees it.
  StarBoundary
  star_boundary(TetMesh &mesh, VertexId v, std::vector<TetId> &scratch);

  /// Is v locked: does its star's feasible region have no interior?
  bool
  is_locked(TetMesh &mesh, VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch);

  /**
   * Face swaps for a locked point (paper §4: flat tets are opened "by a
   * combination of face-swap, reposition ..."): edge removals of the
   * unconstrained edges at @p v and 2-3 flips of the faces through it,
   * each valid under exact orientation, until @p v is no longer locked.
   * Returns whether it was unlocked; counts the flips in @p n_flips.
   */
  bool
  unlock_by_flips(TetMesh &mesh, VertexId v, FeasibleRegionSolver &solver, unsigned int &n_flips,
                  unsigned int max_flips = 16);

  /**
   * Moves the interior Steiner points next to locked point @p v to the
   * barycentres of their own feasible regions (each move valid under exact
   * orientation), stopping as soon as @p v is no longer locked.  A point
   * relocated earlier to its best-quality spot may sit close to the
   * boundary and pin its neighbour there (paper Fig. 4: S2 is freed only
   * once S1 and S3 have moved).
   */
  bool
  unlock_by_moving_neighbours(TetMesh &mesh, const BoundaryConstraints &bc, VertexId v, FeasibleRegionSolver &solver);

  /**
   * Unlocks @p v by relocating it within a larger cavity than its star:
   * its star grown by one, two, then three layers of neighbours across
   * unconstrained faces is re-made as the star of v at the centre of the
   * largest ball that sees the cavity's boundary faces
   * (insert_in_cavity() with the point moved).  Beyond the paper, whose
   * relocation keeps the star's link: when the link itself admits no
   * position (a locked point with flat tets all round), re-linking it is
   * the remaining way out short of a boundary Steiner point.
   */
  bool
  unlock_by_restarring(TetMesh &mesh, VertexId v, FeasibleRegionSolver &solver);

  /// The worst gamma-quality a relocated point's tets may have.  Below it,
  /// the point is as good as on the boundary (volumes that round to zero
  /// or below in floating point), and counts as not moved.
  inline constexpr double min_relocated_quality = 1e-10;

  struct RelocationRounds
  {
    /// Rounds that moved at least one point (the paper's iterations).
    unsigned int iterations = 0;
    /// Points locked before the first round.
    unsigned int locked = 0;
    unsigned int by_laplacian = 0;
    unsigned int by_linear_programming = 0;
    /// Flips made to unlock points that no round could move.
    unsigned int face_swaps = 0;
    /// Locked points removed from the mesh by collapse_point().
    unsigned int collapsed = 0;
    /// Locked points whose neighbourhood was meshed again (remesh_locked_point()).
    unsigned int remeshed = 0;
    /// Points that could not be moved at all.
    std::vector<VertexId> remaining;
  };

  /**
   * Relocates @p points (suppressed Steiner points, in this order within a
   * round) until every one is interior or a round moves none.  A point
   * whose star is already strictly positive is interior without moving.
   * Moved points get state interior in @p bc.
   */
  RelocationRounds
  relocate_suppressed(TetMesh &mesh, BoundaryConstraints &bc, const std::vector<VertexId> &points,
                      FeasibleRegionSolver &solver, const RelocationOptions &options = {},
                      unsigned int max_rounds = 64, bool remesh_locked = true);
} // namespace intact
