/**
 * @file
 * The last step of the optimisation (the paper's Step 8): the worst tet of
 * the whole mesh, and then the next worst, made better one at a time,
 * until the worst can no longer be helped.  The rounds before work on
 * every poor tet at once and stop when a round changes nothing; the
 * objective is the single worst angle, and this step spends its effort
 * there alone.
 */
#pragma once

#include <intact/refinement/domain_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <array>

#include <cstddef>

namespace intact
{
  struct WorstTetsReport
  {
    /// Vertices moved by climb_vertex(), flips (improve_tet_by_flips()),
    /// points put in by remove_by_insertion(), and vertices moved to a
    /// larger cavity (relocate_in_cavity() with its climb).
    std::size_t climbed = 0, flipped = 0, inserted = 0, relocated = 0;
    /// Vertices moved by climb_after_neighbour(), each with its neighbour.
    std::size_t climbed_after_neighbour = 0;
    /// The mesh's worst dihedral angle (degrees) before and after, or
    /// dihedral_bound where no tet is below it.
    double worst_before = 180, worst_after = 180;
    /// The vertices of the tet that could not be helped and ended the
    /// step; invalid_vertex if it ended otherwise (no tet left below the
    /// bound, or the change limit).
    std::array<VertexId, 4> stopped_at{invalid_vertex, invalid_vertex, invalid_vertex, invalid_vertex};
  };

  /**
   * Repeatedly takes the real tet with the smallest dihedral angle, if
   * below @p dihedral_bound degrees, and tries to make it better: each of
   * its free vertices (id >= domain.n_fixed) in turn by climb_vertex(),
   * then each by climb_after_neighbour(), then improve_tet_by_flips(),
   * then remove_by_insertion(), then each free vertex by
   * relocate_in_cavity() with a climb.  Each change raises the worst angle
   * of the tets it replaces or moves, so the mesh's worst angle never
   * falls.  Ends when the worst tet cannot be helped, or after
   * @p max_changes changes.
   * Input vertices never move and constrained faces are never flipped.
   */
  WorstTetsReport
  raise_worst_tets(DomainMesh &domain, double dihedral_bound, FeasibleRegionSolver &solver,
                   std::size_t max_changes = 1000);
} // namespace intact
