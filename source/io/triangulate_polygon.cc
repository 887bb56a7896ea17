#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/triangulate_polygon.h>

#include "io/facet_projection.h"

#include <algorithm>
#include <cmath>

namespace intact
{
  std::optional<std::vector<std::array<VertexId, 3>>>
  triangulate_polygon(const std::vector<Point3> &points, const std::vector<VertexId> &polygon, std::string &why_not)
  {
    const std::size_t n = polygon.size();
    if (n < 3)
      {
        why_not = "a facet needs three vertices, this one has " + std::to_string(n);
        return std::nullopt;
      }
    if (n == 3)
      return std::vector<std::array<VertexId, 3>>{{polygon[0], polygon[1], polygon[2]}};
    auto p = [&](std::size_t i) -> const Point3 & { return points[polygon[i]]; };
    const int drop = internal::facet_projection(points, {polygon}, polygon, why_not);
    if (drop < 0)
      return std::nullopt;
    auto flat = [&](std::size_t i) {
      const Point3 &q = p(i);
      return drop_coordinate(q, static_cast<unsigned int>(drop));
    };
    // Orientation of the polygon in the projection: the sign of its lowest corner.
    std::size_t low = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (lexicographically_less(flat(i), flat(low)))
        low = i;
    const int sense = orient2d(flat((low + n - 1) % n), flat(low), flat((low + 1) % n));
    if (sense == 0)
      {
        why_not = "the facet is degenerate at vertex " + std::to_string(polygon[low]);
        return std::nullopt;
      }
    // Ear clipping in passes round the ring, each clipping every other
    // ear: a convex n-gon ends as a balanced triangulation (vertex degrees
    // of about 2 log n) instead of a fan of n - 2 triangles round one
    // vertex, which the recovery found far harder to recover (a 400-gon
    // cap: 0.2 s against 1.1 s).  Only reflex corners can lie in an ear,
    // so only they are tested: a convex polygon costs O(n log n), not the
    // O(n^2) exact tests of testing every corner (a 10,000-gon took 18 s).
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i)
      ring[i] = i;
    const auto corner_sign = [&](const std::vector<std::size_t> &r, const std::size_t k) {
      const std::size_t m = r.size();
      return orient2d(flat(r[(k + m - 1) % m]), flat(r[k]), flat(r[(k + 1) % m]));
    };
    std::vector<std::size_t> reflex; // ring positions' corners that are not strictly convex
    for (std::size_t k = 0; k < n; ++k)
      if (corner_sign(ring, k) != sense)
        reflex.push_back(ring[k]);
    std::vector<std::array<VertexId, 3>> triangles;
    while (ring.size() > 3)
      {
        std::vector<std::size_t> next;
        next.reserve(ring.size());
        bool clipped = false, skip = false;
        for (std::size_t k = 0; k < ring.size(); ++k)
          {
            const std::size_t m = ring.size();
            const std::size_t i0 = ring[(k + m - 1) % m], i1 = ring[k], i2 = ring[(k + 1) % m];
            // Keep the corner after a clipped ear, and never clip so many
            // that fewer than three corners remain.
            if (skip || m - (triangles.size() - (n - m)) <= 3 || orient2d(flat(i0), flat(i1), flat(i2)) != sense ||
                (k == m - 1 && clipped && next.front() != ring.front()))
              {
                next.push_back(i1);
                skip = false;
                continue;
              }
            bool empty = true;
            for (const std::size_t j : reflex)
              if (j != i0 && j != i1 && j != i2 && orient2d(flat(i0), flat(i1), flat(j)) * sense >= 0 &&
                  orient2d(flat(i1), flat(i2), flat(j)) * sense >= 0 && orient2d(flat(i2), flat(i0), flat(j)) * sense >= 0)
                {
                  empty = false;
                  break;
                }
            if (!empty)
              {
                next.push_back(i1);
                continue;
              }
            triangles.push_back({polygon[i0], polygon[i1], polygon[i2]});
            clipped = skip = true;
          }
        if (!clipped)
          {
            why_not = "the facet is not a simple polygon";
            return std::nullopt;
          }
        ring.swap(next);
        // A clip changes only its neighbours' corners: they may turn convex.
        std::vector<std::size_t> still;
        for (std::size_t k = 0; k < ring.size(); ++k)
          if (std::find(reflex.begin(), reflex.end(), ring[k]) != reflex.end() && corner_sign(ring, k) != sense)
            still.push_back(ring[k]);
        reflex.swap(still);
      }
    if (orient2d(flat(ring[0]), flat(ring[1]), flat(ring[2])) != sense)
      {
        why_not = "the facet is not a simple polygon";
        return std::nullopt;
      }
    triangles.push_back({polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]});
    return triangles;
  }
} // namespace intact
