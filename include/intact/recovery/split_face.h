/**
 * @file
 * A point inserted into a triangle of the mesh: the two tets on it become
 * six (2-6), the triangle three.  The paper's extra Steiner point of the
 * equal-weight cases (§3.2.2, Cases I and II) goes in this way, at the
 * barycentre of a subface whose three corners are Steiner points.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Inserts vertex @p s (already added to @p mesh, strictly inside triangle
   * a b c) into the face a b c: each of its two tets (real or ghost) is
   * split into three by s.  If the face was constrained, so are the three
   * new ones; edge marks are kept.  Returns the six new tets, the three of
   * the tet on the first side first; empty, with nothing changed, if the
   * face does not exist or a new real tet would not be positive.
   */
  std::vector<TetId>
  split_face(TetMesh &mesh, VertexId a, VertexId b, VertexId c, VertexId s);
} // namespace intact
