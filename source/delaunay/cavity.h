/**
 * @file
 * Pieces of the Bowyer–Watson cavity shared by the plain and the
 * constrained insertion.  Private to the library.
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/mesh/tet_mesh.h>

#include "geometry/exact_predicates.h"

#include <algorithm>
#include <vector>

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
   * Turns on the box filters of @p ws (InsertWorkspace::insphere_bound,
   * orient_bound, filter_box) for the bounding box of @p points, which
   * must hold every point of the mesh; insert_point() turns them off if a
   * point outside that box comes.  Nothing happens for no points.
   */
  inline void
  use_box_filters(InsertWorkspace &ws, const std::vector<Point3> &points)
  {
    if (points.empty())
      return;
    Point3 lower = points.front(), upper = lower;
    for (const Point3 &p : points)
      for (int k = 0; k < 3; ++k)
        {
          lower[k] = std::min(lower[k], p[k]);
          upper[k] = std::max(upper[k], p[k]);
        }
    ws.insphere_bound = exact::insphere_box_bound(lower, upper);
    ws.orient_bound = exact::orient_box_bound(lower, upper);
    ws.filter_box = {lower, upper};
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
