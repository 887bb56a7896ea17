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
} // namespace intact
