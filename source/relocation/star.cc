#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/relocation/star.h>

#include <algorithm>
#include <limits>

#include <cmath>

namespace intact
{
  bool
  is_valid_position(const StarBoundary &star, const Point3 &p)
  {
    // A position computed from a degenerate star may be NaN: never valid,
    // and never handed to the exact predicates (which cannot convert it).
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return false;
    if (star.box)
      for (int k = 0; k < 3; ++k)
        if (p[k] < (*star.box)[0][k] || p[k] > (*star.box)[1][k])
          return false;
    for (const auto *list : {&star.faces, &star.constraints})
      for (const Triangle3 &f : *list)
        if (orient3d(f[0], f[1], f[2], p) <= 0)
          return false;
    return true;
  }

  double
  min_quality(const StarBoundary &star, const Point3 &p)
  {
    double q = std::numeric_limits<double>::max();
    for (const Triangle3 &f : star.faces)
      q = std::min(q, gamma_quality(f[0], f[1], f[2], p));
    return q;
  }

  double
  min_quality_down_to(const StarBoundary &star, const Point3 &p, const double floor)
  {
    double q = std::numeric_limits<double>::max();
    for (const Triangle3 &f : star.faces)
      {
        q = std::min(q, gamma_quality(f[0], f[1], f[2], p));
        if (q < floor)
          break;
      }
    return q;
  }

  double
  min_dihedral_cosine(const StarBoundary &star, const Point3 &p)
  {
    double largest = -1;
    for (const Triangle3 &f : star.faces)
      largest = std::max(largest, min_dihedral_cosine(f[0], f[1], f[2], p));
    return largest;
  }

  double
  min_dihedral(const StarBoundary &star, const Point3 &p)
  {
    if (star.faces.empty())
      return 180;
    return dihedral_degrees(min_dihedral_cosine(star, p));
  }

  bool
  min_dihedral_exceeds(const StarBoundary &star, const Point3 &p, const double degrees, const double cosine)
  {
    if (star.faces.empty())
      return 180 > degrees;
    double largest = -1;
    for (const Triangle3 &f : star.faces)
      {
        const double c = min_dihedral_cosine(f[0], f[1], f[2], p);
        // The arccosine does not increase: the star's angle is at most
        // that of c, which is at most degrees.
        if (c >= cosine)
          return false;
        largest = std::max(largest, c);
      }
    return dihedral_degrees(largest) > degrees;
  }

  Point3
  star_vertex_centroid(const StarBoundary &star)
  {
    // Each vertex is on several faces: the distinct ones first (a star has
    // some 14 of them on 60 corners), then sorted, so that the sum runs in
    // one order whatever the order of the faces.
    std::vector<Point3> v;
    v.reserve(32);
    for (const Triangle3 &f : star.faces)
      for (const Point3 &x : f)
        if (std::find(v.begin(), v.end(), x) == v.end())
          v.push_back(x);
    std::sort(v.begin(), v.end());
    Point3 c{0, 0, 0};
    for (const Point3 &x : v)
      for (int k = 0; k < 3; ++k)
        c[k] += x[k];
    for (int k = 0; k < 3; ++k)
      c[k] /= double(std::max<std::size_t>(v.size(), 1));
    return c;
  }
} // namespace intact
