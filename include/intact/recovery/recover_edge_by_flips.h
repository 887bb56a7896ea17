/**
 * @file
 * Recovering a missing edge by flips alone (Algorithm 1, step 3; paper §2).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <string>

namespace intact
{
  /// What recover_edge_by_flips() did.
  struct EdgeRecovery
  {
    enum class Status
    {
      /// The edge is in the mesh (and marked constrained).
      recovered,
      /// No flip made progress: the edge needs a Steiner point (step 4).
      stuck,
      /// The segment passes exactly through another vertex or along a face:
      /// no tetrahedralization has this edge without splitting it.
      blocked,
    };
    Status status = Status::stuck;
    unsigned int n_flips = 0;
    /// Interior points added (recover_edge_in_plane() with a solver only).
    unsigned int new_points = 0;
    std::string reason;
  };

  /**
   * Makes segment @p u - @p v an edge of @p mesh by flips: while the edge is
   * missing, the first face that the segment crosses leaving @p u is
   * removed by a 2-3 flip, or, failing that, one of its edges by edge
   * removal (n -> 2n - 4); a face crossed at an edge has that edge removed.
   * Flips never destroy a constrained face or edge.  The recovered edge is
   * marked constrained in every tet around it.
   *
   * Stops after @p max_flips flips or when no flip is possible, leaving the
   * mesh valid either way.
   *
   * With @p depth > 0, an edge that edge removal cannot remove at once is
   * removed by remove_edge_recursively() with max_level depth - 1, whose
   * flips are rolled back (TetMesh's journal) when it fails.
   *
   * With @p eligibility, no flip makes a face that the segment passes
   * through (remove_edge()'s keep_clear, and the same test before each 2-3
   * flip of the recursion): each flip then takes something from what the
   * segment crosses and adds nothing, so the walk cannot undo its own
   * progress.
   *
   * @pre u and v are used vertices of a mesh closed by ghosts; the segment
   * lies inside the convex hull.
   */
  EdgeRecovery
  recover_edge_by_flips(TetMesh &mesh, VertexId u, VertexId v, unsigned int max_flips = 200,
                        unsigned int depth = 0, bool eligibility = true);
} // namespace intact
