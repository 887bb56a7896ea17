#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/mesh/locate_in_mesh.h>
#include <intact/recovery/name_regions.h>

#include <algorithm>
#include <map>

namespace intact
{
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
          if (const auto &t = surface.triangles[k];
              on_closed_triangle(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]], r.point))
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
