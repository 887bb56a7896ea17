// After stitching: the optimisation of issue 6 (flips, smoothing,
// insertion) on the new tets and the layers around them.  Inside the
// cavity every vertex on its boundary was fixed, so a free vertex just
// outside could not move to help; here it can.  The region's own boundary
// and every constrained face in it stay exactly as they are.
#include "remesh_state.h"

#include <intact/geometry/quality.h>
#include <intact/optimization/optimize_mesh.h>
#include <intact/refinement/domain_mesh.h>

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace intact::remesh
{
  namespace
  {
    double
    worst(const std::vector<Point3> &p, const std::vector<std::array<VertexId, 4>> &tets)
    {
      double w = 180;
      for (const auto &t : tets)
        w = std::min(w, min_dihedral_angle(p[t[0]], p[t[1]], p[t[2]], p[t[3]]));
      return w;
    }
  } // namespace

  std::vector<TetId>
  optimize_region(RemeshState &state, std::vector<TetId> region, const RemeshOptions &options)
  {
    grow_cavity(state, region, 2);
    if (!close_cavity(state, region, 16))
      return {};
    // Fixed: the vertices of the region's boundary faces, of the constrained
    // faces in it, and every surface vertex.  They come first.
    std::unordered_set<TetId> in(region.begin(), region.end());
    SurfaceMesh surface;
    std::vector<VertexId> global;
    std::unordered_map<VertexId, VertexId> local;
    auto fixed = [&](const VertexId v) {
      auto [it, fresh] = local.emplace(v, static_cast<VertexId>(global.size()));
      if (fresh)
        {
          global.push_back(v);
          surface.points.push_back(state.points[v]);
        }
      return it->second;
    };
    for (const TetId t : region)
      for (unsigned int f = 0; f < 4; ++f)
        {
          const TetId n = state.neighbour(t, f);
          const auto g = state.oriented_face(t, f);
          const bool inner = n != invalid_tet && in.count(n);
          if (inner && (n < t || !state.constrained.count(make_face_key(g[0], g[1], g[2]))))
            continue;
          surface.triangles.push_back({fixed(g[0]), fixed(g[1]), fixed(g[2])});
          surface.tags.push_back(0);
        }
    const std::size_t n_fixed = global.size();
    VolumeMesh volume;
    volume.points = surface.points;
    for (const TetId t : region)
      for (const VertexId v : state.tets[t])
        if (!local.count(v))
          {
            if (v < state.n_surface) // a surface vertex strictly inside: keep it fixed
              return {};
            local[v] = static_cast<VertexId>(global.size());
            global.push_back(v);
            volume.points.push_back(state.points[v]);
          }
    for (const TetId t : region)
      {
        const auto &v = state.tets[t];
        volume.tets.push_back({local[v[0]], local[v[1]], local[v[2]], local[v[3]]});
        volume.regions.push_back(state.regions[t]);
      }
    const double before = worst(volume.points, volume.tets);
    DomainMesh domain = make_domain_mesh(surface, volume);
    optimize_mesh(domain, options.refinement.optimization);
    VolumeMesh out = extract_volume_mesh(domain);
    if (worst(out.points, out.tets) <= before)
      return {};
    CavityMesh mesh;
    mesh.ok = true;
    mesh.global.assign(global.begin(), global.begin() + n_fixed);
    mesh.new_points.assign(out.points.begin() + n_fixed, out.points.end());
    mesh.tets = std::move(out.tets);
    mesh.regions = std::move(out.regions);
    return stitch_cavity(state, region, mesh);
  }
} // namespace intact::remesh
