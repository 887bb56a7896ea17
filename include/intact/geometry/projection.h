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
} // namespace intact
