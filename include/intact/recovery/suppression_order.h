/**
 * @file
 * The order in which Steiner points leave the boundary (paper §3.1.2 and
 * §3.2.2), and the random orders the paper compares them with.
 */
#pragma once

#include <intact/recovery/boundary_constraints.h>

#include <cstdint>
#include <random>
#include <vector>

namespace intact
{
  enum class SteinerOrder
  {
    /// Edges: S1, S3, ... then S2, S4, ...; facets: ascending number of
    /// Steiner neighbours.
    paper,
    /// A seeded random permutation (reproducible), as the paper's baseline.
    random,
  };

  /// The interior points of @p chain (u, S1, ..., Sn, v) in suppression order.
  std::vector<VertexId>
  edge_suppression_order(const std::vector<VertexId> &chain, SteinerOrder order, std::mt19937 &random);

  /**
   * The weight of §3.2.2: how many of the face Steiner points of @p facet
   * share a subface with face Steiner point @p s.
   */
  unsigned int
  steiner_weight(TetMesh &mesh, const BoundaryConstraints &bc, std::uint32_t facet, VertexId s,
                 std::vector<TetId> &scratch);
} // namespace intact
