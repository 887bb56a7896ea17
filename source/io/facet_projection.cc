#include <intact/io/triangulate_polygon.h>

#include "io/facet_projection.h"

#include <cmath>

namespace intact::internal
{
  int
  facet_projection(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &loops,
                   const std::vector<VertexId> &corners, std::string &why_not)
  {
    // Files store rounded decimals, so the corners of a planar facet are
    // rarely exactly coplanar: a facet counts as planar when every corner
    // lies within planarity_tolerance (relative to its diameter) of the
    // plane through its centroid with Newell's normal.  This only decides
    // whether to accept the facet; the triangulation's signs are exact.
    double nx = 0, ny = 0, nz = 0, diameter = 0;
    for (const auto &loop : loops)
      for (std::size_t i = 0; i < loop.size(); ++i)
        {
          const Point3 &q = points[loop[i]], &r = points[loop[(i + 1) % loop.size()]];
          nx += (q[1] - r[1]) * (q[2] + r[2]);
          ny += (q[2] - r[2]) * (q[0] + r[0]);
          nz += (q[0] - r[0]) * (q[1] + r[1]);
        }
    Point3 centre{0, 0, 0};
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        const Point3 &q = points[corners[i]];
        for (int k = 0; k < 3; ++k)
          centre[k] += q[k] / double(n);
        for (std::size_t j = 0; j < i; ++j)
          {
            const Point3 &o = points[corners[j]];
            diameter = std::max(diameter, std::hypot(q[0] - o[0], q[1] - o[1], q[2] - o[2]));
          }
      }
    const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(length > 0))
      {
        why_not = "the facet has no area";
        return -1;
      }
    for (const VertexId v : corners)
      {
        const Point3 &q = points[v];
        const double off = std::abs((q[0] - centre[0]) * nx + (q[1] - centre[1]) * ny + (q[2] - centre[2]) * nz) / length;
        if (off > planarity_tolerance * diameter)
          {
            why_not = "the facet is not planar (vertex " + std::to_string(v) + " is " + std::to_string(off / diameter) +
                      " of the facet's size off its plane)";
            return -1;
          }
      }
    // Project along the dominant axis of the normal (floating point only
    // picks the axis; the signs computed in the projection are exact).
    return std::abs(nx) >= std::abs(ny) && std::abs(nx) >= std::abs(nz) ? 0 : std::abs(ny) >= std::abs(nz) ? 1 : 2;
  }
} // namespace intact::internal
