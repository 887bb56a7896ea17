#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/triangulate_polygon.h>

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
    // Files store rounded decimals, so the corners of a planar facet are
    // rarely exactly coplanar: a facet counts as planar when every corner
    // lies within planarity_tolerance (relative to its diameter) of the
    // plane through its centroid with Newell's normal.  This only decides
    // whether to accept the facet; the triangulation's signs are exact.
    double nx = 0, ny = 0, nz = 0, diameter = 0;
    Point3 centre{0, 0, 0};
    for (std::size_t i = 0; i < n; ++i)
      {
        const Point3 &q = p(i), &r = p((i + 1) % n);
        nx += (q[1] - r[1]) * (q[2] + r[2]);
        ny += (q[2] - r[2]) * (q[0] + r[0]);
        nz += (q[0] - r[0]) * (q[1] + r[1]);
        for (int k = 0; k < 3; ++k)
          centre[k] += q[k] / double(n);
        for (std::size_t j = 0; j < i; ++j)
          diameter = std::max(diameter, std::hypot(q[0] - p(j)[0], q[1] - p(j)[1], q[2] - p(j)[2]));
      }
    const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(length > 0))
      {
        why_not = "the facet has no area";
        return std::nullopt;
      }
    for (std::size_t i = 0; i < n; ++i)
      {
        const Point3 &q = p(i);
        const double off = std::abs((q[0] - centre[0]) * nx + (q[1] - centre[1]) * ny + (q[2] - centre[2]) * nz) / length;
        if (off > planarity_tolerance * diameter)
          {
            why_not = "the facet is not planar (vertex " + std::to_string(polygon[i]) + " is " + std::to_string(off / diameter) +
                      " of the facet's size off its plane)";
            return std::nullopt;
          }
      }
    // Project along the dominant axis of the normal (floating point only
    // picks the axis; the signs below are exact).
    const int drop = std::abs(nx) >= std::abs(ny) && std::abs(nx) >= std::abs(nz) ? 0 : std::abs(ny) >= std::abs(nz) ? 1 : 2;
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
