/**
 * @file
 * The 3-2 flip (paper §2): the three tets around an edge become two tets
 * sharing the triangle of the edge's ring.  The inverse of flip_23().
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/flip_status.h>

#include <array>

namespace intact
{
  struct Flip32Result
  {
    FlipStatus status;
    /// The two new tets, sharing the new face (when done).
    std::array<TetId, 2> tets{invalid_tet, invalid_tet};
  };

  /**
   * Replaces the tets around edge @p edge (local edge 0..5, see the
   * anatomy drawing) of tet @p t by two tets, if exactly three tets
   * surround it and the triangle of their three other vertices is crossed
   * by the edge (both new tets strictly positive).  Refuses to remove a
   * constrained edge or a constrained face around it, and does not flip
   * ghosts.
   */
  Flip32Result
  flip_32(TetMesh &mesh, TetId t, unsigned int edge);
} // namespace intact
