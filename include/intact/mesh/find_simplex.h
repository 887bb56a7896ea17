/**
 * @file
 * Finding an edge or a face of a mesh by its vertices, through a vertex
 * star, and marking an edge as a constraint.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * A live tet having both @p u and @p v (a real one if @p real_only), or
   * invalid_tet when u-v is not an edge.  @p scratch holds u's star.
   * @pre u is used.
   */
  TetId
  find_edge_tet(TetMesh &mesh, VertexId u, VertexId v, std::vector<TetId> &scratch, bool real_only = false);

  /// Face (a, b, c) seen from one of its tets, or invalid_face.  @p scratch holds a's star.
  FaceRef
  find_face(TetMesh &mesh, VertexId a, VertexId b, VertexId c, std::vector<TetId> &scratch);

  /**
   * Marks u-v as a constrained edge in every tet around it (the convention
   * of mesh/constraints.h); false, and nothing marked, if u-v is not an edge.
   */
  /**
   * The vertices around edge (u, v) in rotation order (the infinite vertex
   * included where the edge is on the hull); empty if (u, v) is no edge.
   */
  std::vector<VertexId>
  vertices_around_edge(TetMesh &mesh, VertexId u, VertexId v, std::vector<TetId> &scratch);

  bool
  mark_edge_constrained(TetMesh &mesh, VertexId u, VertexId v, std::vector<TetId> &scratch);
} // namespace intact
