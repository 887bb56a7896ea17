/**
 * @file
 * Inline exact predicates for the hot loops (point location, cavity
 * search).  Private to the library: it includes CGAL, which the public
 * headers must not.  The public entry points in
 * include/intact/geometry/predicates.h forward to these.
 */
#pragma once

#include <intact/base/types.h>
#include <intact/geometry/predicates.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/determinant.h>

#include <algorithm>
#include <cmath>

namespace intact::exact
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using CgalPoint = Kernel::Point_3;

  inline CgalPoint
  to_cgal(const Point3 &p)
  {
    return CgalPoint(p[0], p[1], p[2]);
  }

  /**
   * See intact::orient3d().  Two kinds of degenerate quadruple are decided
   * here, exactly, before CGAL: four points in one axis-aligned plane, and
   * two equal points.  CAD surfaces are full of both, and CGAL's
   * semi-static filter cannot decide a determinant of 0: the second went
   * on to the interval filter, the first to exact arithmetic (on
   * cheese.off 4.6 M of 39 M calls were exactly 0; session 22).
   */
  inline int
  orient3d(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    for (int k = 0; k < 3; ++k)
      if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k])
        return 0;
    if (a == b || a == c || a == d || b == c || b == d || c == d)
      return 0;
    return static_cast<int>(CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c), to_cgal(d)));
  }

  /// See intact::insphere().
  inline int
  insphere(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e)
  {
    return static_cast<int>(
      CGAL::side_of_oriented_sphere(to_cgal(a), to_cgal(b), to_cgal(c), to_cgal(d), to_cgal(e)));
  }

  /**
   * The symbolic tie-break of intact::insphere_perturbed(), called only
   * when the exact insphere sign is 0.  Kept out of line: it runs on
   * degenerate input only.
   */
  int
  insphere_tie_break(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e);

  /// See intact::insphere_perturbed().
  inline int
  insphere_perturbed(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e)
  {
    const int s = insphere(a, b, c, d, e);
    return s != 0 ? s : insphere_tie_break(a, b, c, d, e);
  }

  /// The extents of a box, each rounded up (they are themselves rounded
  /// differences), and the smallest and largest of them.
  struct BoxExtents
  {
    double x, y, z, smallest, largest;
  };

  inline BoxExtents
  box_extents(const Point3 &lower, const Point3 &upper)
  {
    const double up = 1 + 1e-12;
    const double dx = (upper[0] - lower[0]) * up, dy = (upper[1] - lower[1]) * up, dz = (upper[2] - lower[2]) * up;
    return {dx, dy, dz, std::min({dx, dy, dz}), std::max({dx, dy, dz})};
  }

  /**
   * A static filter for insphere when every point lies in a box known in
   * advance (a batch Delaunay build): CGAL's semi-static filter for
   * Side_of_oriented_sphere_3 bounds the rounding error of its determinant
   * by 1.2466136531027298e-13 * mx * my * mz * m^2, where mx, my, mz are the
   * largest coordinate differences of the call and m the largest of them.
   * The box's extents bound every call's differences, so the same formula
   * evaluated once bounds them all; the determinant below is computed
   * exactly as CGAL's filter computes it.  Returns 0 (no filter) when the
   * extents leave the range in which that bound holds.
   */
  inline double
  insphere_box_bound(const Point3 &lower, const Point3 &upper)
  {
    const BoxExtents e = box_extents(lower, upper);
    if (!(e.smallest >= 1e-58) || !(e.largest < 1e61))
      return 0;
    return 1.2466136531027298e-13 * e.x * e.y * e.z * e.largest * e.largest * (1 + 1e-12);
  }

  /// The same for orient3d: CGAL's semi-static bound for Orientation_3 is
  /// 5.1107127829973299e-15 * mx * my * mz.
  inline double
  orient_box_bound(const Point3 &lower, const Point3 &upper)
  {
    const BoxExtents e = box_extents(lower, upper);
    if (!(e.smallest >= 1e-97) || !(e.largest < 1e102))
      return 0;
    return 5.1107127829973299e-15 * e.x * e.y * e.z * (1 + 1e-12);
  }

  /// The sign of CGAL's orientation(a, b, c, d) for points in the box of
  /// @p bound (orient_box_bound(), > 0), computed as CGAL's filter does,
  /// or 2 when the filter cannot decide.
  [[gnu::flatten]] inline int
  orient3d_filtered(const double bound, const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const double det = CGAL::determinant(b[0] - a[0], b[1] - a[1], b[2] - a[2], c[0] - a[0], c[1] - a[1], c[2] - a[2],
                                         d[0] - a[0], d[1] - a[1], d[2] - a[2]);
    return det > bound ? 1 : det < -bound ? -1 : 2;
  }

  /// The sign of CGAL's side_of_oriented_sphere(a, b, c, d, e) for points in
  /// the box of @p bound (insphere_box_bound()), or 2 when the filter
  /// cannot decide and the exact predicate must.  Flattened: the
  /// determinant is inlined into the cavity search (a call costs 10%).
  [[gnu::flatten]] inline int
  insphere_filtered(const double bound, const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d,
                    const Point3 &e)
  {
    const double ax = a[0] - e[0], ay = a[1] - e[1], az = a[2] - e[2];
    const double bx = b[0] - e[0], by = b[1] - e[1], bz = b[2] - e[2];
    const double cx = c[0] - e[0], cy = c[1] - e[1], cz = c[2] - e[2];
    const double dx = d[0] - e[0], dy = d[1] - e[1], dz = d[2] - e[2];
    const double a2 = ax * ax + ay * ay + az * az, b2 = bx * bx + by * by + bz * bz;
    const double c2 = cx * cx + cy * cy + cz * cz, d2 = dx * dx + dy * dy + dz * dz;
    // Rows a, c, b, d: the order of CGAL's filter, whose sign is the predicate's.
    const double det = CGAL::determinant(ax, ay, az, a2, cx, cy, cz, c2, bx, by, bz, b2, dx, dy, dz, d2);
    return det > bound ? 1 : det < -bound ? -1 : 2;
  }

  /// insphere_perturbed(), first through the box filter when @p bound > 0.
  /// The fallback is the out-of-line intact::insphere_perturbed(): inlining
  /// CGAL's whole filtered predicate into the cavity search only bloats it.
  inline int
  insphere_perturbed(const double bound, const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d,
                     const Point3 &e)
  {
    if (bound > 0)
      if (const int s = insphere_filtered(bound, a, b, c, d, e); __builtin_expect(s != 2, 1))
        return s;
    return intact::insphere_perturbed(a, b, c, d, e);
  }
} // namespace intact::exact
