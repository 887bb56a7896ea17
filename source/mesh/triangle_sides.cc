#include <intact/mesh/triangle_sides.h>

#include <algorithm>

namespace intact
{
  std::vector<TriangleSide>
  sorted_triangle_sides(const SurfaceMesh &s)
  {
    std::vector<TriangleSide> sides;
    sides.reserve(3 * s.triangles.size());
    for (std::uint32_t k = 0; k < s.triangles.size(); ++k)
      for (std::uint8_t i = 0; i < 3; ++i)
        {
          const VertexId a = s.triangles[k][i], b = s.triangles[k][(i + 1) % 3];
          sides.push_back({std::min(a, b), std::max(a, b), k, i, a < b});
        }
    std::sort(sides.begin(), sides.end());
    return sides;
  }
} // namespace intact
