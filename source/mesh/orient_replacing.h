/**
 * @file
 * The one orientation test every local operation asks: the sign of tet t
 * with its vertex f replaced by a point.  Private to the library (inline,
 * with CGAL, for the walk and the cavity search).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include "geometry/exact_predicates.h"

namespace intact::internal
{
  /**
   * Sign of tet @p t with vertex @p f replaced by @p p, i.e. which side of
   * face f (see the anatomy drawing) p lies on: +1 on vertex f's side.
   * @pre the other three vertices of t are finite.
   */
  inline int
  orient_replacing(const TetMesh &mesh, const TetId t, const unsigned int f, const Point3 &p)
  {
    const VertexId *v = mesh.vertices(t);
    const Point3 *q[4];
    for (unsigned int i = 0; i < 4; ++i)
      q[i] = i == f ? &p : &mesh.point(v[i]);
    return exact::orient3d(*q[0], *q[1], *q[2], *q[3]);
  }

  /// The same, first through the static box filter when @p bound > 0
  /// (exact::orient_box_bound(); every point must lie in that box).
  inline int
  orient_replacing(const TetMesh &mesh, const TetId t, const unsigned int f, const Point3 &p, const double bound)
  {
    const VertexId *v = mesh.vertices(t);
    const Point3 *q[4];
    for (unsigned int i = 0; i < 4; ++i)
      q[i] = i == f ? &p : &mesh.point(v[i]);
    if (bound > 0)
      {
        if (const int s = exact::orient3d_filtered(bound, *q[0], *q[1], *q[2], *q[3]); __builtin_expect(s != 2, 1))
          return s;
        return intact::orient3d(*q[0], *q[1], *q[2], *q[3]); // out of line: rare here
      }
    return exact::orient3d(*q[0], *q[1], *q[2], *q[3]);
  }
} // namespace intact::internal
