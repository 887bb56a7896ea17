#include <intact/recovery/triangle_index.h>

#include <algorithm>

namespace intact
{
  TriangleIndex::TriangleIndex(const SurfaceMesh &surface)
  {
    std::vector<std::pair<FaceKey, std::uint32_t>> faces;
    faces.reserve(surface.triangles.size());
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        faces.emplace_back(make_face_key(t[0], t[1], t[2]), k);
      }
    // A repeated triangle maps to its first copy.
    std::stable_sort(faces.begin(), faces.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    const std::size_t n = surface.points.size();
    start.assign(n + 1, 0);
    for (const auto &f : faces)
      ++start[f.first[0] + 1];
    for (std::size_t v = 0; v < n; ++v)
      start[v + 1] += start[v];
    others.reserve(faces.size());
    triangle.reserve(faces.size());
    for (const auto &f : faces)
      {
        others.push_back({f.first[1], f.first[2]});
        triangle.push_back(f.second);
      }
  }
} // namespace intact
