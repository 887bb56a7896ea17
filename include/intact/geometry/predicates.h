/**
 * @file
 * Exact geometric predicates on raw doubles.
 *
 * Every combinatorial decision of intact (is this tet positive, is this
 * point inside that circumsphere) is taken here and nowhere else, through
 * CGAL's Exact_predicates_inexact_constructions_kernel: a floating-point
 * filter answers most calls, and exact arithmetic takes over when the
 * filter cannot certify the sign.  No epsilon is involved.
 *
 * The functions return a sign as an int: +1, 0 or -1.  CGAL stays out of
 * this header; the hot loops of the Delaunay module include an inline
 * version of the same predicates (source/geometry/exact_predicates.h).
 */
#pragma once

#include <intact/base/types.h>

namespace intact
{
  /**
   * Sign of det(b - a, c - a, d - a): +1 when (a, b, c, d) is a positively
   * oriented tetrahedron, i.e. d lies on the positive side of the plane
   * through a, b, c (seen from d, a b c turn clockwise).  This is also the
   * orientation deal.II requires of a simplex cell.
   */
  int
  orient3d(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /**
   * Position of @p e relative to the circumsphere of (a, b, c, d):
   * for a positively oriented tet, +1 when e is strictly inside, 0 when on
   * the sphere, -1 when outside.  The sign flips with the orientation.
   */
  int
  insphere(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e);

  /**
   * insphere() with ties broken by a symbolic perturbation, for a
   * positively oriented tet (a, b, c, d) and a point e distinct from its
   * vertices.  Never returns 0.
   *
   * The perturbation lifts point p to |p|^2 + eps^rank(p) on the paraboloid,
   * with eps infinitesimal and the ranks given by the lexicographic order of
   * the coordinates (the largest point is perturbed most).  It is one
   * consistent perturbation of the whole point set, so the Delaunay
   * tetrahedralization it defines is unique even for cospherical input
   * (grids, points on a sphere), depends only on the point set (not on the
   * insertion order or the indices), and every local decision agrees with
   * every other one.
   *
   * When the exact sign is 0, the first non-vanishing term of the expansion
   * in eps decides: for the highest-ranked point, if it is e, e moves out of
   * the sphere (-1); if it is vertex v of the tet, the sign is the
   * orientation of the tet with v replaced by e.
   */
  int
  insphere_perturbed(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e);

  /// Lexicographic (x, then y, then z) strict order of points.
  inline bool
  lexicographically_less(const Point3 &p, const Point3 &q)
  {
    if (p[0] != q[0])
      return p[0] < q[0];
    if (p[1] != q[1])
      return p[1] < q[1];
    return p[2] < q[2];
  }

  /**
   * Sign of the 2D orientation of (a, b, c) in the xy-plane (z ignored):
   * +1 when c lies to the left of the directed line a -> b.
   */
  int
  orient2d(const Point3 &a, const Point3 &b, const Point3 &c);

  /// True when the three points lie on one line (exactly).
  bool
  collinear(const Point3 &a, const Point3 &b, const Point3 &c);

  /**
   * For four coplanar points, of which a, b, c are not collinear: +1 when c
   * and d lie on the same side of the line a-b in their plane, -1 when on
   * opposite sides, 0 when d lies on the line (CGAL's coplanar_orientation).
   */
  int
  coplanar_orientation(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /**
   * True when segment @p s - @p t passes through the closed triangle
   * (@p a, @p b, @p c) from one side of its plane to the other: s and t
   * strictly on opposite sides, and the segment's line meets the triangle
   * (its interior, an edge or a vertex).  A segment that ends on the
   * triangle's plane, or lies in it, does not pass through.
   */
  inline bool
  segment_passes_through_triangle(const Point3 &s, const Point3 &t, const Point3 &a, const Point3 &b,
                                  const Point3 &c)
  {
    if (orient3d(a, b, c, s) * orient3d(a, b, c, t) >= 0)
      return false;
    const int s1 = orient3d(s, t, a, b), s2 = orient3d(s, t, b, c), s3 = orient3d(s, t, c, a);
    return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  }
} // namespace intact
