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

namespace intact::exact
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using CgalPoint = Kernel::Point_3;

  inline CgalPoint
  to_cgal(const Point3 &p)
  {
    return CgalPoint(p[0], p[1], p[2]);
  }

  /// See intact::orient3d().
  inline int
  orient3d(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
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
} // namespace intact::exact
