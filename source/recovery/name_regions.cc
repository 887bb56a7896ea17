#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/mesh/locate_in_mesh.h>
#include <intact/recovery/name_regions.h>

#include <algorithm>
#include <map>

namespace intact
{
  namespace
  {
    /// True when @p p lies on the closed triangle @p t (exact).
    bool
    on_triangle(const SurfaceMesh &surface, const std::array<VertexId, 3> &t, const Point3 &p)
    {
      const Point3 &a = surface.points[t[0]], &b = surface.points[t[1]], &c = surface.points[t[2]];
      if (orient3d(a, b, c, p) != 0)
        return false;
      const unsigned int drop = non_degenerate_drop(a, b, c);
      if (drop > 2)
        return false; // a degenerate triangle bounds nothing (validation refuses them)
      const Point3 A = drop_coordinate(a, drop), B = drop_coordinate(b, drop), C = drop_coordinate(c, drop),
                   P = drop_coordinate(p, drop);
      const int s1 = orient2d(A, B, P), s2 = orient2d(B, C, P), s3 = orient2d(C, A, P);
      return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
    }
  } // namespace

  void
  name_regions(VolumeMesh &mesh, const SurfaceMesh &surface, const std::vector<RegionMarker> &points)
  {
    if (points.empty())
      return;
    const TetLocator locator(mesh);
    std::map<int, int> id_of; // old region -> given id
    std::map<int, std::size_t> named_by;
    int largest = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      {
        const RegionMarker &r = points[i];
        if (r.id < 1)
          throw RegionMarkerError(i, r.point, "gives the id " + std::to_string(r.id) + ": region ids start at 1");
        for (std::size_t k = 0; k < surface.triangles.size(); ++k)
          if (on_triangle(surface, surface.triangles[k], r.point))
            throw RegionMarkerError(i, r.point, "lies on input triangle " + std::to_string(k) + ": it names no single region");
        const MeshLocation where = locator.locate(r.point);
        if (!where.inside)
          throw RegionMarkerError(i, r.point, "lies outside the meshed domain (or in a hole)");
        // Off the input triangles, every tet holding the point is in one region.
        const int old = mesh.regions[where.tet];
        const auto [it, fresh] = id_of.emplace(old, r.id);
        if (!fresh && it->second != r.id)
          throw RegionMarkerError(i, r.point, "gives id " + std::to_string(r.id) + " to the region that region point " +
                                                 std::to_string(named_by[old]) + " gave id " +
                                                 std::to_string(it->second));
        named_by.emplace(old, i);
        largest = std::max(largest, r.id);
      }
    // Unnamed regions after the largest given id, in their old order.
    std::vector<int> old_ids(mesh.regions.begin(), mesh.regions.end());
    std::sort(old_ids.begin(), old_ids.end());
    old_ids.erase(std::unique(old_ids.begin(), old_ids.end()), old_ids.end());
    for (const int old : old_ids)
      if (!id_of.count(old))
        id_of.emplace(old, ++largest);
    for (int &region : mesh.regions)
      region = id_of.at(region);
  }
} // namespace intact
