/**
 * @file
 * Planar figures in 3D seen in a coordinate plane: dropping one coordinate
 * copies doubles, so exact 2D orientations of the projections are exact
 * signs in the figure's own plane for points that lie on it.  The two
 * remaining coordinates keep their cyclic order (y, z), (z, x) or (x, y),
 * so the 2D sense is the 3D sense seen from the positive dropped axis.
 * Used by polygon triangulation, facet recovery, suppression and the
 * self-intersection test.
 */
#pragma once

#include <intact/geometry/predicates.h>

namespace intact
{
  /// p without coordinate @p drop (0, 1 or 2), as (u, v, 0).
  inline Point3
  drop_coordinate(const Point3 &p, const unsigned int drop)
  {
    return {p[(drop + 1) % 3], p[(drop + 2) % 3], 0.0};
  }

  /// The first coordinate whose dropping leaves triangle (a, b, c) non-degenerate
  /// under exact orient2d; 3 if the triangle is degenerate (collinear corners).
  inline unsigned int
  non_degenerate_drop(const Point3 &a, const Point3 &b, const Point3 &c)
  {
    unsigned int drop = 0;
    while (drop < 3 && orient2d(drop_coordinate(a, drop), drop_coordinate(b, drop), drop_coordinate(c, drop)) == 0)
      ++drop;
    return drop;
  }

  /// True when @p p lies on the closed triangle (a, b, c), exactly; a
  /// degenerate triangle holds no point (input validation refuses them).
  inline bool
  on_closed_triangle(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &p)
  {
    if (orient3d(a, b, c, p) != 0)
      return false;
    const unsigned int drop = non_degenerate_drop(a, b, c);
    if (drop > 2)
      return false;
    const Point3 A = drop_coordinate(a, drop), B = drop_coordinate(b, drop), C = drop_coordinate(c, drop),
                 P = drop_coordinate(p, drop);
    const int s1 = orient2d(A, B, P), s2 = orient2d(B, C, P), s3 = orient2d(C, A, P);
    return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  }
} // namespace intact
