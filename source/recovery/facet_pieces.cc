#include <intact/recovery/facet_pieces.h>

#include "recovery/facet_plane.h"

#include <algorithm>
#include <cmath>

namespace intact
{
  namespace
  {
    /// The smallest angle (radians) of the projected triangle a b c.
    double
    smallest_angle(const Point3 &a, const Point3 &b, const Point3 &c)
    {
      const Point3 *p[3] = {&a, &b, &c};
      double worst = M_PI;
      for (int i = 0; i < 3; ++i)
        {
          const Point3 &o = *p[i], &x = *p[(i + 1) % 3], &y = *p[(i + 2) % 3];
          const double ux = x[0] - o[0], uy = x[1] - o[1], vx = y[0] - o[0], vy = y[1] - o[1];
          worst = std::min(worst, std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy));
        }
      return worst;
    }
  } // namespace

  std::vector<std::array<VertexId, 3>>
  facet_pieces(const BoundaryConstraints &bc, const SurfaceMesh &surface, const std::uint32_t facet,
               const std::vector<Point3> &points)
  {
    const auto &t = surface.triangles[facet];
    std::vector<VertexId> polygon;
    for (unsigned int j = 0; j < 3; ++j)
      {
        std::vector<VertexId> chain = bc.chain(bc.facet_edges[facet][j]);
        if (chain.front() != t[j])
          std::reverse(chain.begin(), chain.end());
        polygon.insert(polygon.end(), chain.begin(), chain.end() - 1);
      }
    if (polygon.size() == 3)
      return {t};
    const internal::FacetPlane plane(points[t[0]], points[t[1]], points[t[2]]);
    std::vector<Point3> flat;
    for (const VertexId v : polygon)
      flat.push_back(plane.project(points[v]));
    std::vector<std::size_t> ring(polygon.size());
    for (std::size_t i = 0; i < ring.size(); ++i)
      ring[i] = i;
    std::vector<std::array<VertexId, 3>> pieces;
    while (ring.size() > 3)
      {
        const std::size_t n = ring.size();
        std::size_t best = n;
        double best_angle = -1;
        for (std::size_t i = 0; i < n; ++i)
          {
            const std::size_t a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
            const Point3 &pa = points[polygon[a]], &pb = points[polygon[b]], &pc = points[polygon[c]];
            if (plane.side2d(pa, pb, pc) <= 0)
              continue;
            bool empty = true;
            for (std::size_t j = 0; j < n && empty; ++j)
              {
                const std::size_t q = ring[j];
                if (q == a || q == b || q == c)
                  continue;
                const Point3 &pq = points[polygon[q]];
                empty = plane.side2d(pa, pb, pq) < 0 || plane.side2d(pb, pc, pq) < 0 || plane.side2d(pc, pa, pq) < 0;
              }
            const double angle = empty ? smallest_angle(flat[a], flat[b], flat[c]) : -1;
            if (angle > best_angle)
              best = i, best_angle = angle;
          }
        if (best == n)
          return {};
        pieces.push_back({polygon[ring[(best + n - 1) % n]], polygon[ring[best]], polygon[ring[(best + 1) % n]]});
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
      }
    if (plane.side2d(points[polygon[ring[0]]], points[polygon[ring[1]]], points[polygon[ring[2]]]) <= 0)
      return {};
    pieces.push_back({polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]});
    return pieces;
  }
} // namespace intact
