/**
 * @file
 * The ring of tets around an edge.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /// The tets around an edge u-v, in rotation order, and the ring vertices
  /// between them: tets[i] is (u, v, ring[i-1], ring[i]) up to order.
  struct EdgeRing
  {
    VertexId u = invalid_vertex, v = invalid_vertex;
    std::vector<TetId> tets;
    std::vector<VertexId> ring;
  };

  /// Why collect_edge_ring() stopped.
  enum class EdgeRingStatus
  {
    complete,
    /// A ghost tet is in the ring (a hull edge) and ghosts were not allowed.
    ghost,
    /// The edge or a face around it is constrained and that was not allowed.
    constrained,
    /// More than the allowed number of tets.
    too_long,
  };

  /**
   * Walks around local edge @p edge of tet @p t and fills @p ring, in
   * rotation order.  Stops early at a ghost (unless @p allow_ghosts), at a
   * constrained edge or face around the edge (unless @p allow_constrained),
   * or after @p max_tets tets.
   */
  EdgeRingStatus
  collect_edge_ring(const TetMesh &mesh, TetId t, unsigned int edge, EdgeRing &ring, unsigned int max_tets = 64,
                    bool allow_constrained = false, bool allow_ghosts = false);

  /**
   * Calls @p visit on each tet around edge @p u - @p v, starting at @p t
   * (which has both), in rotation order, until it returns false; true if
   * it never did.  No vector is filled: for the hot walks that only test
   * or mark each tet, and those that stop after a step or two.
   */
  template <typename Visit>
  bool
  walk_edge_ring(const TetMesh &mesh, const TetId t, const VertexId u, const VertexId v, const Visit &visit)
  {
    // Each tet is (u, v, x, y), entered through face u-v-x and left
    // through u-v-y, the face opposite x; y is then the shared vertex.
    TetId current = t;
    VertexId shared = invalid_vertex;
    do
      {
        if (!visit(current))
          return false;
        const unsigned int pu = mesh.local_index(current, u), pv = mesh.local_index(current, v);
        unsigned int y = 0;
        while (y == pu || y == pv || mesh.vertex(current, y) == shared)
          ++y;
        unsigned int x = 0;
        while (x == pu || x == pv || x == y)
          ++x;
        shared = mesh.vertex(current, y);
        current = tet_of(mesh.neighbor(current, x));
      }
    while (current != t);
    return true;
  }
} // namespace intact
