#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/triangulate_polygon.h>

#include "io/facet_projection.h"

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
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i)
      ring[i] = i;
    std::vector<std::array<VertexId, 3>> triangles;
    std::size_t guard = 0;
    while (ring.size() > 3)
      {
        bool clipped = false;
        for (std::size_t k = 0; k < ring.size() && !clipped; ++k)
          {
            const std::size_t i0 = ring[(k + ring.size() - 1) % ring.size()], i1 = ring[k], i2 = ring[(k + 1) % ring.size()];
            if (orient2d(flat(i0), flat(i1), flat(i2)) != sense)
              continue; // reflex or flat corner
            bool empty = true;
            for (const std::size_t j : ring)
              if (j != i0 && j != i1 && j != i2 && orient2d(flat(i0), flat(i1), flat(j)) * sense >= 0 &&
                  orient2d(flat(i1), flat(i2), flat(j)) * sense >= 0 && orient2d(flat(i2), flat(i0), flat(j)) * sense >= 0)
                empty = false;
            if (!empty)
              continue;
            triangles.push_back({polygon[i0], polygon[i1], polygon[i2]});
            ring.erase(ring.begin() + std::ptrdiff_t(k));
            clipped = true;
          }
        if (!clipped || ++guard > n)
          {
            why_not = "the facet is not a simple polygon";
            return std::nullopt;
          }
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
