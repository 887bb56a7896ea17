/**
 * @file
 * Edge removal that first shrinks the edge's ring by 2-3 flips, removing
 * the edges that block those flips the same way, a few levels deep (paper
 * §2: "local element swaps", taken further than one flip).
 *
 * remove_edge() triangulates the ring of an edge in one n -> 2n - 4 step,
 * which needs a ring polygon whose triangles all make positive tets.  CAD
 * models and extrusions, with their long thin triangles and cospherical
 * vertices, give rings that no triangulation serves.  Each face a-b-p of
 * the star of edge a-b can instead be flipped away by a 2-3 flip, which
 * takes p out of the ring; a ring of 3 is then removed by the 3-2 flip.
 * A 2-3 flip on a-b-p is blocked only when edge a-p or b-p is reflex in
 * the two tets on the face, and that edge is removed in turn, one level
 * deeper.  Flips never touch a constrained face or edge.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <array>

namespace intact
{
  /// How far remove_edge_recursively() may go.
  struct RecursiveRemovalLimits
  {
    /// Levels of blocking edges removed below the first edge.
    unsigned int max_level = 2;
    /// Flips in all, across the levels; decremented as they are made.
    unsigned int flip_budget = 64;
    /// Edges tried in all, across the levels (failed tries cost no flip).
    unsigned int try_budget = 64;
    /// A segment being recovered, or null: no flip may make a face it
    /// passes through (remove_edge()'s keep_clear).
    const std::array<Point3, 2> *keep_clear = nullptr;
  };

  /**
   * Removes edge @p a - @p b of tet @p t from @p mesh, if it is an
   * unconstrained edge, by remove_edge(), else by 2-3 flips on its faces
   * (and, where those are blocked, removal of the blocking edges,
   * recursively), until the ring is small enough for remove_edge().  True
   * if a-b is no longer an edge.  The flips of a deeper level that fails
   * are rolled back (TetMesh's journal); those of this level stay when it
   * fails: the caller rolls them back if it wants.
   */
  bool
  remove_edge_recursively(TetMesh &mesh, TetId t, VertexId a, VertexId b, RecursiveRemovalLimits &limits,
                          unsigned int level = 0);
} // namespace intact
