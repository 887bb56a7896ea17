/**
 * @file
 * The ring of tets around an edge.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/flip_status.h>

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

  /**
   * Walks around local edge @p edge of tet @p t.  Returns done with the
   * ring, or ghost when a ghost tet is in it (a hull edge),
   * wrong_configuration when the ring has more than @p max_tets tets, and
   * constrained when the edge or a face around it is constrained and
   * @p allow_constrained is false.
   */
  FlipStatus
  collect_edge_ring(const TetMesh &mesh, TetId t, unsigned int edge, EdgeRing &ring, unsigned int max_tets = 64,
                    bool allow_constrained = false);
} // namespace intact
