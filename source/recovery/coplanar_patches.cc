#include <intact/geometry/predicates.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/coplanar_patches.h>

#include "base/union_find.h"

#include <algorithm>
#include <cstdint>
#include <map>

namespace intact
{
  std::vector<std::vector<std::size_t>>
  coplanar_patches(TetMesh &mesh, const SurfaceMesh &surface, const std::vector<std::size_t> &missing)
  {
    std::vector<std::size_t> sorted = missing;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> parent(sorted.size());
    for (std::size_t i = 0; i < parent.size(); ++i)
      parent[i] = i;
    std::map<std::uint64_t, std::size_t> first_use;
    std::vector<TetId> scratch;
    for (std::size_t i = 0; i < sorted.size(); ++i)
      {
        const auto &t = surface.triangles[sorted[i]];
        for (int j = 0; j < 3; ++j)
          {
            const VertexId a = t[j], b = t[(j + 1) % 3];
            const auto [it, fresh] = first_use.emplace(make_edge_key(a, b), i);
            if (fresh)
              continue;
            const auto &o = surface.triangles[sorted[it->second]];
            const VertexId apex = o[0] + o[1] + o[2] - a - b;
            const auto &p = surface.points;
            if (orient3d(p[t[0]], p[t[1]], p[t[2]], p[apex]) == 0 && find_edge_tet(mesh, a, b, scratch) == invalid_tet)
              parent[internal::find_root(parent, i)] = internal::find_root(parent, it->second);
          }
      }
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < sorted.size(); ++i)
      groups[internal::find_root(parent, i)].push_back(sorted[i]);
    std::vector<std::vector<std::size_t>> patches;
    for (auto &[root, g] : groups)
      patches.push_back(std::move(g));
    std::sort(patches.begin(), patches.end());
    return patches;
  }
} // namespace intact
