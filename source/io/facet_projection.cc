#include <intact/io/triangulate_polygon.h>

#include "io/facet_projection.h"

#include <algorithm>
#include <cmath>

namespace intact::internal
{
  int
  facet_projection(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &loops,
                   const std::vector<VertexId> &corners, std::string &why_not)
  {
    // Files store rounded decimals, so the corners of a planar facet are
    // rarely exactly coplanar: a facet counts as planar when every corner
    // lies within planarity_tolerance (relative to its size, the diagonal
    // of its bounding box: linear in the corners, where the diameter was
    // quadratic) of the plane through its centroid with Newell's normal.
    // This only decides whether to accept the facet; the triangulation's
    // signs are exact.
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
    if (n == 0)
      {
        why_not = "the facet has no corners";
        return -1;
      }
    Point3 lo = points[corners.front()], hi = lo;
    for (std::size_t i = 0; i < n; ++i)
      {
        const Point3 &q = points[corners[i]];
        for (int k = 0; k < 3; ++k)
          {
            centre[k] += q[k] / double(n);
            lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
          }
      }
    diameter = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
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
