#include <intact/base/exceptions.h>

#include "io/surface_checks.h"
#include "base/union_find.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace intact::internal
{
  std::vector<SurfaceProblem>
  non_manifold_vertices(const SurfaceMesh &s, const std::vector<TriangleSide> &h, const std::size_t max, std::size_t &n)
  {
    n = 0;
    // Union-find over the corners (triangle, vertex): two corners of the
    // same vertex join when their triangles share an edge at that vertex.
    std::vector<std::size_t> parent(3 * s.triangles.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto corner = [&s](const std::uint32_t k, const VertexId v) {
      const auto &t = s.triangles[k];
      return 3 * std::size_t(k) + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
    };
    std::vector<char> interface_vertex(s.points.size(), 0);
    for (std::size_t i = 0; i < h.size();)
      {
        std::size_t j = i;
        while (j < h.size() && h[j].low == h[i].low && h[j].high == h[i].high)
          ++j;
        if (j - i != 2)
          interface_vertex[h[i].low] = interface_vertex[h[i].high] = 1;
        else
          for (const VertexId v : {h[i].low, h[i].high})
            parent[internal::find_root(parent, corner(h[i].triangle, v))] =
              internal::find_root(parent, corner(h[i + 1].triangle, v));
        i = j;
      }
    std::vector<std::size_t> fans(s.points.size(), 0);
    for (std::size_t c = 0; c < parent.size(); ++c)
      if (internal::find_root(parent, c) == c)
        ++fans[s.triangles[c / 3][c % 3]];
    std::vector<SurfaceProblem> messages;
    for (VertexId v = 0; v < s.points.size(); ++v)
      if (fans[v] > 1 && !interface_vertex[v] && ++n <= max)
        messages.push_back({SurfaceProblem::Kind::non_manifold_vertex,
                            "non-manifold vertex " + std::to_string(v) + " at " + to_string(s.points[v]) + ": " +
                              std::to_string(fans[v]) + " separate fans of triangles meet there",
                            {},
                            {v},
                            {s.points[v]}});
    return messages;
  }

  std::vector<SurfaceProblem>
  near_duplicate_vertices(const SurfaceMesh &s, const double relative, const std::size_t max, std::size_t &n)
  {
    n = 0;
    std::vector<SurfaceProblem> messages;
    if (s.points.size() < 2)
      return messages;
    Point3 lo = s.points[0], hi = lo;
    for (const Point3 &p : s.points)
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
    const double tolerance = relative * diagonal;
    std::vector<VertexId> order(s.points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&s](VertexId a, VertexId b) { return s.points[a] < s.points[b]; });
    // A sweep along x: only points within the tolerance in x can be close.
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size(); ++j)
        {
          const Point3 &p = s.points[order[i]], &q = s.points[order[j]];
          if (q[0] - p[0] > tolerance)
            break;
          const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                     (p[2] - q[2]) * (p[2] - q[2]));
          if (d <= tolerance && ++n <= max)
            messages.push_back({SurfaceProblem::Kind::near_duplicate_vertex,
                                "vertices " + std::to_string(std::min(order[i], order[j])) + " and " +
                                  std::to_string(std::max(order[i], order[j])) + " at " + to_string(p) + " are " +
                                  std::to_string(d) + " apart (" + std::to_string(d / diagonal) +
                                  " of the model's size): kept apart, but the tets between them will be needles",
                                {},
                                {std::min(order[i], order[j]), std::max(order[i], order[j])},
                                {p, q}});
        }
    return messages;
  }

  std::size_t
  inconsistently_oriented_edges(const std::vector<TriangleSide> &h, std::string &example)
  {
    std::size_t n = 0;
    for (std::size_t i = 0; i < h.size();)
      {
        std::size_t j = i;
        while (j < h.size() && h[j].low == h[i].low && h[j].high == h[i].high)
          ++j;
        if (j - i == 2 && h[i].forward == h[i + 1].forward && n++ == 0)
          example = "edge " + std::to_string(h[i].low) + "-" + std::to_string(h[i].high) + " of triangles " +
                    std::to_string(h[i].triangle) + " and " + std::to_string(h[i + 1].triangle);
        i = j;
      }
    return n;
  }
} // namespace intact::internal
