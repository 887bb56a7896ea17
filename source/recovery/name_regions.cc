#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/mesh/locate_in_mesh.h>
#include <intact/recovery/name_regions.h>
#include <intact/recovery/triangle_index.h>

#include <algorithm>
#include <map>

namespace intact
{
  namespace
  {
    /**
     * For each marker that names a triangle's side, the region of the tet
     * on that side (0 if none: outside the domain, or the triangle is no
     * face), -1 for the markers that name a point.  One pass over the
     * tets' faces, exact: the side is orient3d()'s sign of the tet's fourth
     * vertex against the triangle as the input orders it.
     */
    std::vector<int>
    regions_beside_triangles(const VolumeMesh &mesh, const SurfaceMesh &surface,
                             const std::vector<RegionMarker> &markers)
    {
      std::vector<int> region(markers.size(), -1);
      std::multimap<std::int64_t, std::size_t> by_triangle;
      for (std::size_t i = 0; i < markers.size(); ++i)
        if (markers[i].triangle >= 0)
          {
            region[i] = 0;
            if (std::size_t(markers[i].triangle) >= surface.triangles.size())
              throw RegionMarkerError(i, markers[i].point,
                                      "names input triangle " + std::to_string(markers[i].triangle) + " of " +
                                        std::to_string(surface.triangles.size()));
            by_triangle.emplace(markers[i].triangle, i);
          }
      if (by_triangle.empty())
        return region;
      const TriangleIndex index(surface);
      for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &v = mesh.tets[t];
            const auto &fv = tet_numbering::face_vertex[f];
            const std::int64_t k = index.find(make_face_key(v[fv[0]], v[fv[1]], v[fv[2]]));
            if (k < 0)
              continue;
            const auto [from, to] = by_triangle.equal_range(k);
            if (from == to)
              continue;
            const auto &c = surface.triangles[k];
            const int side =
              orient3d(surface.points[c[0]], surface.points[c[1]], surface.points[c[2]], mesh.points[v[f]]);
            for (auto it = from; it != to; ++it)
              if (side == markers[it->second].side)
                region[it->second] = mesh.regions[t];
          }
      return region;
    }

    /// Gives region @p old the id of marker @p i, or throws if another marker gave it another.
    void
    name(const std::size_t i, const int old, const RegionMarker &r, std::map<int, int> &id_of,
         std::map<int, std::size_t> &named_by)
    {
      const auto [it, fresh] = id_of.emplace(old, r.id);
      if (!fresh && it->second != r.id)
        throw RegionMarkerError(i, r.point, "gives id " + std::to_string(r.id) + " to the region that region point " +
                                               std::to_string(named_by[old]) + " gave id " +
                                               std::to_string(it->second));
      named_by.emplace(old, i);
    }
  } // namespace

  void
  name_regions(VolumeMesh &mesh, const SurfaceMesh &surface, const std::vector<RegionMarker> &points)
  {
    if (points.empty())
      return;
    const TetLocator locator(mesh);
    const std::vector<int> beside = regions_beside_triangles(mesh, surface, points);
    std::map<int, int> id_of; // old region -> given id
    std::map<int, std::size_t> named_by;
    int largest = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      {
        const RegionMarker &r = points[i];
        if (r.id < 1)
          throw RegionMarkerError(i, r.point, "gives the id " + std::to_string(r.id) + ": region ids start at 1");
        if (r.triangle >= 0)
          {
            if (beside[i] <= 0)
              throw RegionMarkerError(i, r.point,
                                      "names the side of input triangle " + std::to_string(r.triangle) +
                                        " outside the meshed domain (or in a hole)");
            name(i, beside[i], r, id_of, named_by);
            largest = std::max(largest, r.id);
            continue;
          }
        for (std::size_t k = 0; k < surface.triangles.size(); ++k)
          if (const auto &t = surface.triangles[k];
              on_closed_triangle(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]], r.point))
            throw RegionMarkerError(i, r.point, "lies on input triangle " + std::to_string(k) + ": it names no single region");
        const MeshLocation where = locator.locate(r.point);
        if (!where.inside)
          throw RegionMarkerError(i, r.point, "lies outside the meshed domain (or in a hole)");
        // Off the input triangles, every tet holding the point is in one region.
        name(i, mesh.regions[where.tet], r, id_of, named_by);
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
