#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/geometry/quality.h>
#include <intact/io/find_self_intersections.h>

#include "geometry/exact_predicates.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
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

    /// Are x and y strictly on one side of the plane of (a, b, c)?
    bool
    strictly_one_side(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &x, const Point3 &y)
    {
      const int sx = orient3d(a, b, c, x);
      return sx != 0 && sx == orient3d(a, b, c, y);
    }

    bool
    intersect(const SurfaceMesh &s, const std::uint32_t i, const std::uint32_t j)
    {
      const auto &t = s.triangles[i], &u = s.triangles[j];
      // The shared corners, and the others of each triangle (no allocation:
      // this runs for every pair of overlapping boxes, most of which are
      // neighbours).
      std::array<VertexId, 3> shared{}, ot{}, ou{};
      std::size_t n_shared = 0, n_ot = 0, n_ou = 0;
      for (const VertexId x : t)
        (std::find(u.begin(), u.end(), x) != u.end() ? shared[n_shared++] : ot[n_ot++]) = x;
      for (const VertexId x : u)
        if (std::find(t.begin(), t.end(), x) == t.end())
          ou[n_ou++] = x;
      auto pt = [&](VertexId v) -> const Point3 & { return s.points[v]; };
      if (n_shared == 3)
        return false; // a repeated triangle, reported as such
      if (n_shared == 2)
        {
          const Point3 &a = pt(shared[0]), &b = pt(shared[1]), &c = pt(ot[0]), &d = pt(ou[0]);
          if (orient3d(a, b, c, d) != 0)
            return false;
          const Projection p(a, b, c);
          return p.side(a, b, c) * p.side(a, b, d) > 0; // folded onto each other
        }
      if (n_shared == 0)
        {
          // Most pairs of boxes that overlap hold triangles that a plane
          // separates: one exact orientation each, before CGAL's test.
          if (strictly_one_side(pt(t[0]), pt(t[1]), pt(t[2]), pt(u[0]), pt(u[1])) &&
              orient3d(pt(t[0]), pt(t[1]), pt(t[2]), pt(u[0])) == orient3d(pt(t[0]), pt(t[1]), pt(t[2]), pt(u[2])))
            return false;
          const K::Triangle_3 T(to_cgal(pt(t[0])), to_cgal(pt(t[1])), to_cgal(pt(t[2])));
          const K::Triangle_3 U(to_cgal(pt(u[0])), to_cgal(pt(u[1])), to_cgal(pt(u[2])));
          return CGAL::do_intersect(T, U);
        }
      // One shared vertex a: an opposite edge crosses the other triangle,
      // or, coplanar, the corners at a overlap.  If one triangle's opposite
      // edge is strictly on one side of the other's plane, the triangles
      // meet in a only.
      const Point3 &a = pt(shared[0]), &b = pt(ot[0]), &c = pt(ot[1]), &d = pt(ou[0]), &e = pt(ou[1]);
      if (strictly_one_side(a, b, c, d, e) || strictly_one_side(a, d, e, b, c))
        return false;
      const K::Triangle_3 T(to_cgal(a), to_cgal(b), to_cgal(c)), U(to_cgal(a), to_cgal(d), to_cgal(e));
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
    CGAL::Bbox_3 all; // of every box, for the sweep's axis
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
            collinear(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]))
          continue; // degenerate: reported by the validation itself
        CGAL::Bbox_3 b = to_cgal(surface.points[t[0]]).bbox() + to_cgal(surface.points[t[1]]).bbox() +
                         to_cgal(surface.points[t[2]]).bbox();
        boxes.emplace_back(b, k);
        all += b;
      }
    std::vector<TrianglePair> pairs;
    n_pairs = 0;
    const auto test = [&](const Box &x, const Box &y) {
      const std::uint32_t i = std::min(x.info(), y.info()), j = std::max(x.info(), y.info());
      if (intersect(surface, i, j))
        {
          ++n_pairs;
          pairs.push_back({i, j});
        }
    };
    // A few thousand boxes: a sweep along the longest side of the model
    // finds the overlapping pairs (closed boxes, as CGAL's default) faster
    // than CGAL's segment tree, whose setup was 3% of a whole run on
    // eight.off's 634 triangles (perf).  Its cost grows with the pairs that
    // overlap along that side alone, so larger inputs keep the tree.  The
    // pairs are sorted below either way.
    constexpr std::size_t max_boxes_to_sweep = 2048;
    if (boxes.size() <= max_boxes_to_sweep)
      {
        int axis = 0;
        for (int d = 1; d < 3; ++d)
          if (all.max(d) - all.min(d) > all.max(axis) - all.min(axis))
            axis = d;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        std::sort(boxes.begin(), boxes.end(), [&](const Box &x, const Box &y) {
          return x.min_coord(axis) != y.min_coord(axis) ? x.min_coord(axis) < y.min_coord(axis) : x.info() < y.info();
        });
        for (std::size_t a = 0; a < boxes.size(); ++a)
          for (std::size_t b = a + 1; b < boxes.size() && boxes[b].min_coord(axis) <= boxes[a].max_coord(axis); ++b)
            if (boxes[b].min_coord(u) <= boxes[a].max_coord(u) && boxes[a].min_coord(u) <= boxes[b].max_coord(u) &&
                boxes[b].min_coord(w) <= boxes[a].max_coord(w) && boxes[a].min_coord(w) <= boxes[b].max_coord(w))
              test(boxes[a], boxes[b]);
      }
    else
      CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
    std::sort(pairs.begin(), pairs.end(),
              [](const TrianglePair &p, const TrianglePair &q) { return std::tie(p.first, p.second) < std::tie(q.first, q.second); });
    if (pairs.size() > max_pairs)
      pairs.resize(max_pairs);
    return pairs;
  }

  namespace
  {
    /// Where segment (p, q) meets the plane of (a, b, c), p and q strictly
    /// on its two sides: interpolated by the two signed volumes, which are
    /// finite for coordinates in the supported range, so never NaN.
    Point3
    plane_crossing(const Point3 &p, const Point3 &q, const Point3 &a, const Point3 &b, const Point3 &c)
    {
      const double vp = signed_volume(a, b, c, p), vq = signed_volume(a, b, c, q);
      const double t = vp == vq ? 0.5 : vp / (vp - vq);
      return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
    }
  } // namespace

  Point3
  contact_point(const SurfaceMesh &s, const TrianglePair &pair)
  {
    // No CGAL constructions: Epick's intersection of near-coplanar
    // triangles built NaN points, which CGAL's exact fallback then refused
    // with SIGFPE (found by tests/fuzz).  An edge of one triangle that
    // passes through the other (decided exactly) gives the point; else,
    // for triangles in one plane, a corner of one inside the other.
    const std::array<std::uint32_t, 2> k{pair.first, pair.second};
    const auto pt = [&](const std::uint32_t t, const int c) -> const Point3 & { return s.points[s.triangles[t][c]]; };
    for (int i = 0; i < 2; ++i)
      {
        const std::uint32_t edges = k[i], other = k[1 - i];
        const Point3 &a = pt(other, 0), &b = pt(other, 1), &c = pt(other, 2);
        for (int e = 0; e < 3; ++e)
          {
            const Point3 &p = pt(edges, e), &q = pt(edges, (e + 1) % 3);
            if (segment_passes_through_triangle(p, q, a, b, c))
              return plane_crossing(p, q, a, b, c);
          }
      }
    for (int i = 0; i < 2; ++i)
      for (int c = 0; c < 3; ++c)
        {
          const std::uint32_t other = k[1 - i];
          const Point3 &x = pt(k[i], c);
          if (on_closed_triangle(pt(other, 0), pt(other, 1), pt(other, 2), x))
            return x;
        }
    const Point3 &a = pt(k[0], 0), &b = pt(k[0], 1), &c = pt(k[0], 2);
    return {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  }
} // namespace intact
