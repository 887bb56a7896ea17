#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/find_self_intersections.h>

#include "geometry/exact_predicates.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace intact
{
  namespace
  {
    using K = exact::Kernel;
    using exact::to_cgal;

    /// Exact 2D signs in a coordinate plane triangle (a, b, c) does not degenerate in.
    struct Projection
    {
      Projection(const Point3 &a, const Point3 &b, const Point3 &c)
        : drop(non_degenerate_drop(a, b, c) % 3)
      {}
      int
      side(const Point3 &a, const Point3 &b, const Point3 &c) const
      {
        return orient2d(drop_coordinate(a, drop), drop_coordinate(b, drop), drop_coordinate(c, drop));
      }
      unsigned int drop;
    };

    /// Is q strictly inside the angle at a of triangle (a, b, c), all coplanar?
    bool
    in_sector(const Projection &p, const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &q)
    {
      const int s = p.side(a, b, c);
      return s * p.side(a, b, q) > 0 && s * p.side(a, q, c) > 0;
    }

    bool
    intersect(const SurfaceMesh &s, const std::uint32_t i, const std::uint32_t j)
    {
      const auto &t = s.triangles[i], &u = s.triangles[j];
      std::vector<VertexId> shared;
      for (const VertexId x : t)
        if (std::find(u.begin(), u.end(), x) != u.end())
          shared.push_back(x);
      auto pt = [&](VertexId v) -> const Point3 & { return s.points[v]; };
      auto others = [&](const std::array<VertexId, 3> &tri) {
        std::vector<VertexId> o;
        for (const VertexId x : tri)
          if (std::find(shared.begin(), shared.end(), x) == shared.end())
            o.push_back(x);
        return o;
      };
      const K::Triangle_3 T(to_cgal(pt(t[0])), to_cgal(pt(t[1])), to_cgal(pt(t[2])));
      const K::Triangle_3 U(to_cgal(pt(u[0])), to_cgal(pt(u[1])), to_cgal(pt(u[2])));
      if (shared.empty())
        return CGAL::do_intersect(T, U);
      if (shared.size() == 3)
        return false; // a repeated triangle, reported as such
      const auto ot = others(t), ou = others(u);
      if (shared.size() == 2)
        {
          const Point3 &a = pt(shared[0]), &b = pt(shared[1]), &c = pt(ot[0]), &d = pt(ou[0]);
          if (orient3d(a, b, c, d) != 0)
            return false;
          const Projection p(a, b, c);
          return p.side(a, b, c) * p.side(a, b, d) > 0; // folded onto each other
        }
      // One shared vertex a: an opposite edge crosses the other triangle,
      // or, coplanar, the corners at a overlap.
      const Point3 &a = pt(shared[0]), &b = pt(ot[0]), &c = pt(ot[1]), &d = pt(ou[0]), &e = pt(ou[1]);
      if (CGAL::do_intersect(K::Segment_3(to_cgal(b), to_cgal(c)), U) ||
          CGAL::do_intersect(K::Segment_3(to_cgal(d), to_cgal(e)), T))
        return true;
      if (orient3d(a, b, c, d) != 0 || orient3d(a, b, c, e) != 0)
        return false;
      const Projection p(a, b, c);
      return in_sector(p, a, b, c, d) || in_sector(p, a, b, c, e) || in_sector(p, a, d, e, b) ||
             in_sector(p, a, d, e, c);
    }
  } // namespace

  std::vector<TrianglePair>
  find_self_intersections(const SurfaceMesh &surface, const std::size_t max_pairs, std::size_t &n_pairs)
  {
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
    std::vector<Box> boxes;
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
            collinear(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]))
          continue; // degenerate: reported by the validation itself
        CGAL::Bbox_3 b = to_cgal(surface.points[t[0]]).bbox() + to_cgal(surface.points[t[1]]).bbox() +
                         to_cgal(surface.points[t[2]]).bbox();
        boxes.emplace_back(b, k);
      }
    std::vector<TrianglePair> pairs;
    n_pairs = 0;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box &x, const Box &y) {
      const std::uint32_t i = std::min(x.info(), y.info()), j = std::max(x.info(), y.info());
      if (intersect(surface, i, j))
        {
          ++n_pairs;
          pairs.push_back({i, j});
        }
    });
    std::sort(pairs.begin(), pairs.end(),
              [](const TrianglePair &p, const TrianglePair &q) { return std::tie(p.first, p.second) < std::tie(q.first, q.second); });
    if (pairs.size() > max_pairs)
      pairs.resize(max_pairs);
    return pairs;
  }
} // namespace intact
