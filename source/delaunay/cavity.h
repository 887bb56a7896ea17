/**
 * @file
 * Pieces of the Bowyer–Watson cavity shared by the plain and the
 * constrained insertion.  Private to the library.
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/mesh/tet_mesh.h>

namespace intact::internal
{
  inline constexpr std::uint16_t in_cavity = TetMesh::mark_a;
  inline constexpr std::uint16_t known_outside = TetMesh::mark_b;

  /// The marks a new tet built on face f inherits from the cavity tet: the
  /// face's own bit and the bits of the three edges of that face.
  inline constexpr std::uint16_t inherited_mask[4] = {0x381, 0x262, 0x154, 0x0B8};

  /// Records face f of cavity tet t as a boundary face, the new tet named.
  inline void
  add_boundary_face(const TetMesh &mesh, InsertWorkspace &ws, const TetId t, const unsigned int f, const VertexId v)
  {
    auto &b = ws.boundary.emplace_back();
    b.vertices = mesh.tet(t);
    b.vertices[f] = v;
    b.outside = mesh.neighbor(t, f);
    b.face = f;
    b.flags = mesh.flags(t) & inherited_mask[f];
  }

  /**
   * Shrinks the cavity in @p ws (marked in_cavity, grown from @p seed
   * without crossing constrained faces) until it keeps every constrained
   * face and edge and is star-shaped from vertex @p v, then rebuilds the
   * boundary list.  False, with every mark cleared, if even the seed must
   * go.
   */
  bool
  shrink_cavity_to_constraints(TetMesh &mesh, VertexId v, TetId seed, InsertWorkspace &ws);
} // namespace intact::internal
