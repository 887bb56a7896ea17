/**
 * @file
 * Renumbering the vertices of a mesh.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Gives vertex @p v the new id `new_id[v]`: rewrites every tet, permutes
   * the points to match, and recomputes every vertex's incident tet from
   * the tets (so a builder may leave those stale until then).
   *
   * The Delaunay builder inserts points in spatial order under ids of that
   * order, so that the points of neighbouring tets are neighbours in memory
   * (input order is often random, and every predicate reads four or five
   * points), then renumbers back to the caller's ids with this one pass.
   *
   * @pre new_id is a permutation of 0 .. n_vertices()-1.
   * @warning Every VertexId held outside the mesh changes meaning.
   */
  void
  renumber_vertices(TetMesh &mesh, const std::vector<VertexId> &new_id);
} // namespace intact
