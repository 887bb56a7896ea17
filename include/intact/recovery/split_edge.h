/**
 * @file
 * Splitting a mesh edge at a point on it: every tet around the edge is cut
 * in two.  This is how a face Steiner point is put where an edge crosses a
 * missing facet (paper §3, "intersection points on the boundary facets are
 * taken as Steiner points"): the crossing edge is gone afterwards for
 * certain, which a Delaunay insertion beside a constraint cannot promise.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

namespace intact
{
  /**
   * Splits edge (p, q) at vertex @p s (already added to the mesh, with no
   * tets).  Refused (false, mesh unchanged) if the edge is absent, touches
   * a ghost, is constrained or lies on a constrained face, or if any new tet
   * would not be strictly positive under exact orientation.
   */
  bool
  split_edge(TetMesh &mesh, VertexId p, VertexId q, VertexId s);
} // namespace intact
