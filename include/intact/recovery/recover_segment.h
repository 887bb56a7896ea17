/**
 * @file
 * Recovering a missing edge with Steiner points where flips do not
 * suffice (Algorithm 1, step 4, for edges).
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/mesh/tet_mesh.h>

#include <string>
#include <vector>

namespace intact
{
  /// What recover_segment() did.
  struct SegmentRecovery
  {
    /// True when every piece of the chain is an edge of the mesh.
    bool recovered = false;
    /**
     * The edge as a chain u, S1, ..., Sn, v of mesh vertices, ordered from
     * u: the Steiner points S_i split it (the order the suppression of
     * §3.1.2 needs).  Each consecutive pair is a constrained edge.
     */
    std::vector<VertexId> chain;
    unsigned int n_flips = 0;
    std::string reason;
  };

  /**
   * Makes segment u-v present, as one edge or as a chain of edges through
   * Steiner points: each piece is first recovered by flips
   * (recover_edge_by_flips()); a piece that flips cannot recover is split
   * at its midpoint (or, if that cannot be inserted, at a nearby fraction
   * between 3/10 and 7/10), inserted by the constrained insertion
   * (InsertWorkspace::respect_constraints), and both halves are recovered
   * in turn.  Midpoints keep the pieces balanced; where exactly a Steiner
   * point sits on the edge does not matter, as it is suppressed later.
   *
   * Gives up (recovered = false, with the reason) when the segment passes
   * through another vertex, when a midpoint cannot be inserted, or after
   * @p max_steiner Steiner points; the mesh is valid either way.
   */
  SegmentRecovery
  recover_segment(TetMesh &mesh, VertexId u, VertexId v, InsertWorkspace &workspace, unsigned int max_steiner = 64,
                  bool flip_eligibility = true);
} // namespace intact
