#include <intact/geometry/predicates.h>
#include <intact/mesh/ray_parity.h>

namespace intact
{
  namespace
  {
    /// Crossing of the segment with triangle (p, q, r): 1 through its inside, 0 not, -1 degenerate.
    int
    crosses(const Point3 &from, const Point3 &to, const Point3 &p, const Point3 &q, const Point3 &r)
    {
      const int sf = orient3d(p, q, r, from), st = orient3d(p, q, r, to);
      if (sf * st > 0)
        return 0;
      if (sf == 0 || st == 0)
        return -1;
      const int s1 = orient3d(from, to, p, q), s2 = orient3d(from, to, q, r), s3 = orient3d(from, to, r, p);
      if (s1 == 0 || s2 == 0 || s3 == 0)
        return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0) ? -1 : 0;
      return (s1 > 0) == (s2 > 0) && (s2 > 0) == (s3 > 0) ? 1 : 0;
    }
  } // namespace

  RayParity
  crossing_parity(const SurfaceMesh &s, const std::vector<std::size_t> &triangles, const Point3 &from,
                  const Point3 &to, const std::size_t skip)
  {
    const bool has_skip = skip < s.triangles.size();
    const auto &k = has_skip ? s.triangles[skip] : s.triangles.front();
    std::size_t crossings = 0;
    const auto test = [&](const std::size_t j) {
      if (j == skip)
        return true;
      const auto &w = s.triangles[j];
      const Point3 &p = s.points[w[0]], &q = s.points[w[1]], &r = s.points[w[2]];
      // A triangle in skip's own plane holds the start only if it overlaps
      // skip, which a valid surface never does.
      if (has_skip && orient3d(p, q, r, from) == 0 && orient3d(s.points[k[0]], s.points[k[1]], s.points[k[2]], p) == 0 &&
          orient3d(s.points[k[0]], s.points[k[1]], s.points[k[2]], q) == 0 &&
          orient3d(s.points[k[0]], s.points[k[1]], s.points[k[2]], r) == 0)
        return true;
      const int c = crosses(from, to, p, q, r);
      crossings += c == 1;
      return c >= 0;
    };
    if (triangles.empty())
      {
        for (std::size_t j = 0; j < s.triangles.size(); ++j)
          if (!test(j))
            return RayParity::degenerate;
      }
    else
      for (const std::size_t j : triangles)
        if (!test(j))
          return RayParity::degenerate;
    return crossings % 2 == 1 ? RayParity::odd : RayParity::even;
  }
} // namespace intact
