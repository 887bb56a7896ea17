#include <intact/geometry/predicates.h>

#include "geometry/exact_predicates.h"

#include "base/assert.h"

#include <algorithm>

namespace intact
{
  namespace exact
  {
    int
    insphere_tie_break(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e)
    {
      // Rank the five points, most perturbed (lexicographically largest)
      // first; see the documentation of intact::insphere_perturbed().
      const Point3 *points[5] = {&a, &b, &c, &d, &e};
      unsigned int order[5] = {0, 1, 2, 3, 4};
      std::sort(order, order + 5, [&](unsigned int i, unsigned int j) {
        return lexicographically_less(*points[j], *points[i]);
      });
      for (const unsigned int k : order)
        {
          if (k == 4)
            return -1; // lifting e moves it out of the sphere
          const Point3 *tet[4] = {&a, &b, &c, &d};
          tet[k] = &e;
          const int o = orient3d(*tet[0], *tet[1], *tet[2], *tet[3]);
          if (o != 0)
            return o;
        }
      Assert(false, dealii::ExcInternalError()); // e is always reached
      return -1;
    }
  } // namespace exact

  int
  orient3d(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    return exact::orient3d(a, b, c, d);
  }

  int
  insphere(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e)
  {
    return exact::insphere(a, b, c, d, e);
  }

  int
  insphere_perturbed(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e)
  {
    return exact::insphere_perturbed(a, b, c, d, e);
  }

  int
  orient2d(const Point3 &a, const Point3 &b, const Point3 &c)
  {
    using P2 = exact::Kernel::Point_2;
    return static_cast<int>(CGAL::orientation(P2(a[0], a[1]), P2(b[0], b[1]), P2(c[0], c[1])));
  }

  bool
  collinear(const Point3 &a, const Point3 &b, const Point3 &c)
  {
    return CGAL::collinear(exact::to_cgal(a), exact::to_cgal(b), exact::to_cgal(c));
  }

  int
  coplanar_orientation(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    Assert(orient3d(a, b, c, d) == 0, dealii::ExcMessage("coplanar_orientation() of points not in one plane"));
    return static_cast<int>(
      CGAL::coplanar_orientation(exact::to_cgal(a), exact::to_cgal(b), exact::to_cgal(c), exact::to_cgal(d)));
  }
} // namespace intact
