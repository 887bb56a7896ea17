/**
 * @file
 * The plane of an input triangle as the recovery sees it: exact sides of
 * its plane (orient3d on its three corners) and exact 2D orientations in
 * the coordinate plane it projects onto best.  Dropping a coordinate copies
 * doubles, so the 2D signs are exact for the projected points; they are the
 * signs in the facet for every point that lies on it exactly, and the
 * nearest thing for Steiner points, which lie on it only up to rounding.
 * Private to the library.
 */
#pragma once

#include <intact/geometry/projection.h>

#include <cmath>

namespace intact::internal
{
  class FacetPlane
  {
  public:
    FacetPlane(const Point3 &a, const Point3 &b, const Point3 &c)
      : corners{a, b, c}
    {
      const double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                           (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                           (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
      drop = std::fabs(n[0]) >= std::fabs(n[1]) && std::fabs(n[0]) >= std::fabs(n[2]) ? 0
             : std::fabs(n[1]) >= std::fabs(n[2])                                    ? 1
                                                                                     : 2;
      sign = 1;
      sign = side2d(a, b, c);
    }

    /// Point p with coordinate `drop` removed, as (x, y, 0).
    Point3
    project(const Point3 &p) const
    {
      return drop_coordinate(p, drop);
    }

    /// +1 if r is left of p->q in the facet's own orientation (corner order), -1 right, 0 on the line.
    int
    side2d(const Point3 &p, const Point3 &q, const Point3 &r) const
    {
      return sign * orient2d(project(p), project(q), project(r));
    }

    /// Exact side of the facet's plane (orient3d of the corners and p).
    int
    side3d(const Point3 &p) const
    {
      return orient3d(corners[0], corners[1], corners[2], p);
    }

    /// Barycentric coordinates of p projected into the facet (floating point).
    std::array<double, 3>
    barycentric(const Point3 &p) const
    {
      const Point3 a = project(corners[0]), b = project(corners[1]), c = project(corners[2]), q = project(p);
      const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
      const double l1 = ((q[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (q[1] - a[1])) / det;
      const double l2 = ((b[0] - a[0]) * (q[1] - a[1]) - (q[0] - a[0]) * (b[1] - a[1])) / det;
      return {1 - l1 - l2, l1, l2};
    }

    /// The point of the facet with barycentric coordinates l.
    Point3
    at(const std::array<double, 3> &l) const
    {
      Point3 p;
      for (unsigned int d = 0; d < 3; ++d)
        p[d] = l[0] * corners[0][d] + l[1] * corners[1][d] + l[2] * corners[2][d];
      return p;
    }

    std::array<Point3, 3> corners;
    unsigned int drop;
    int sign;
  };
} // namespace intact::internal
