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

#include <algorithm>
#include <array>
#include <vector>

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

  /// Does @p p lie on one of @p triangles?  A box test first, in doubles
  /// (exact: a point outside a triangle's box is not on it), then the
  /// exact test.
  inline bool
  on_any_triangle(const std::vector<std::array<Point3, 3>> &triangles, const Point3 &p)
  {
    for (const auto &t : triangles)
      {
        bool outside = false;
        for (unsigned int d = 0; d < 3 && !outside; ++d)
          outside = p[d] < std::min({t[0][d], t[1][d], t[2][d]}) || p[d] > std::max({t[0][d], t[1][d], t[2][d]});
        if (!outside && on_closed_triangle(t[0], t[1], t[2], p))
          return true;
      }
    return false;
  }

  /**
   * True when segment @p s - @p t, in the plane of triangle (@p a, @p b,
   * @p c), meets the open triangle: an end strictly inside, or a proper
   * crossing of a side.  Such an edge keeps the triangle from being a face
   * as surely as one that passes through it, and no point on it can be a
   * face Steiner point off the triangle's sides.
   */
  inline bool
  coplanar_segment_crosses_triangle(const Point3 &s, const Point3 &t, const Point3 &a, const Point3 &b,
                                    const Point3 &c)
  {
    if (orient3d(a, b, c, s) != 0 || orient3d(a, b, c, t) != 0)
      return false;
    const unsigned int drop = non_degenerate_drop(a, b, c);
    if (drop > 2)
      return false;
    const Point3 A = drop_coordinate(a, drop), B = drop_coordinate(b, drop), C = drop_coordinate(c, drop),
                 S = drop_coordinate(s, drop), T = drop_coordinate(t, drop);
    const int sense = orient2d(A, B, C);
    const auto strictly_inside = [&](const Point3 &p) {
      return orient2d(A, B, p) == sense && orient2d(B, C, p) == sense && orient2d(C, A, p) == sense;
    };
    if (strictly_inside(S) || strictly_inside(T))
      return true;
    const Point3 corners[3] = {A, B, C};
    for (unsigned int i = 0; i < 3; ++i)
      {
        const Point3 &p = corners[i], &q = corners[(i + 1) % 3];
        if (orient2d(p, q, S) * orient2d(p, q, T) < 0 && orient2d(S, T, p) * orient2d(S, T, q) < 0)
          return true;
      }
    return false;
  }

  /// Does segment @p s - @p t pass through one of @p triangles
  /// (segment_passes_through_triangle()), or cross one in its plane
  /// (coplanar_segment_crosses_triangle())?  A box test first, in doubles.
  inline bool
  passes_through_any(const std::vector<std::array<Point3, 3>> &triangles, const Point3 &s, const Point3 &t)
  {
    for (const auto &f : triangles)
      {
        bool apart = false;
        for (unsigned int d = 0; d < 3 && !apart; ++d)
          apart = std::max(s[d], t[d]) < std::min({f[0][d], f[1][d], f[2][d]}) ||
                  std::min(s[d], t[d]) > std::max({f[0][d], f[1][d], f[2][d]});
        if (!apart && (segment_passes_through_triangle(s, t, f[0], f[1], f[2]) ||
                       coplanar_segment_crosses_triangle(s, t, f[0], f[1], f[2])))
          return true;
      }
    return false;
  }
} // namespace intact
