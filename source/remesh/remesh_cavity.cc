// One cavity meshed again through the recovery engine: its boundary faces
// and the constrained faces inside it are the input surface of
// recover_boundary(), so every one of them is a face afterwards and no
// Steiner point is left on them (issue 3's guarantees, issue 7's use).
#include "remesh_state.h"

#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/io/find_self_intersections.h>
#include <intact/recovery/recover_boundary.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace intact::remesh
{
  namespace
  {
    /// A face of the cavity's input surface, and the regions on its sides.
    struct FaceSides
    {
      std::array<VertexId, 3> oriented; // local ids; `positive` on its positive side
      int positive = -1, negative = -1; // -1: outside the cavity
    };

    /// The cavity's input surface in local ids, with the sides of each face.
    struct CavitySurface
    {
      SurfaceMesh surface;
      std::vector<VertexId> global;
      /// Per triangle: the tet on its other side, outside the cavity, if any.
      std::vector<TetId> outside;
      std::unordered_map<FaceKey, FaceSides, FaceKeyHash> sides;
    };

    CavitySurface
    cavity_surface(const RemeshState &state, const std::vector<TetId> &cavity)
    {
      CavitySurface c;
      std::unordered_set<TetId> in(cavity.begin(), cavity.end());
      std::unordered_map<VertexId, VertexId> local;
      auto local_of = [&](const VertexId v) {
        auto [it, fresh] = local.emplace(v, static_cast<VertexId>(c.global.size()));
        if (fresh)
          {
            c.global.push_back(v);
            c.surface.points.push_back(state.points[v]);
          }
        return it->second;
      };
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const TetId n = state.neighbour(t, f);
            const bool inside_face = n != invalid_tet && in.count(n);
            const auto g = state.oriented_face(t, f);
            if (inside_face && (n < t || !state.constrained.count(make_face_key(g[0], g[1], g[2]))))
              continue; // an ordinary face between two cavity tets, or seen from n already
            FaceSides s;
            s.oriented = {local_of(g[0]), local_of(g[1]), local_of(g[2])};
            s.positive = state.regions[t];
            s.negative = inside_face ? state.regions[n] : -1;
            c.sides[make_face_key(s.oriented[0], s.oriented[1], s.oriented[2])] = s;
            c.surface.triangles.push_back(s.oriented);
            c.surface.tags.push_back(0);
            c.outside.push_back(inside_face ? invalid_tet : n);
          }
      return c;
    }

    /// The old region of each tet of @p out, by the recorded sides of its faces.
    bool
    map_regions(const CavitySurface &c, VolumeMesh &out, std::string &failure)
    {
      std::map<int, int> region_of; // recover_boundary's region -> ours (-1: outside the cavity)
      for (std::size_t i = 0; i < out.tets.size(); ++i)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &t = out.tets[i];
            const auto it = c.sides.find(make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4]));
            if (it == c.sides.end())
              continue;
            const auto &o = it->second.oriented;
            const int side = orient3d(out.points[o[0]], out.points[o[1]], out.points[o[2]], out.points[t[f]]);
            const int region = side > 0 ? it->second.positive : it->second.negative;
            const auto [r, fresh] = region_of.emplace(out.regions[i], region);
            if (r->second != region)
              {
                failure = "the remeshed cavity's regions do not match the old ones";
                return false;
              }
          }
      // A cell outside the cavity (inside a hole the cavity surrounds) goes.
      std::size_t kept = 0;
      for (std::size_t i = 0; i < out.tets.size(); ++i)
        {
          const auto it = region_of.find(out.regions[i]);
          if (it == region_of.end())
            {
              failure = "a region of the remeshed cavity touches none of its faces";
              return false;
            }
          if (it->second < 0)
            continue;
          out.tets[kept] = out.tets[i];
          out.regions[kept++] = it->second;
        }
      out.tets.resize(kept);
      out.regions.resize(kept);
      return true;
    }

    double
    mean_edge_length(const RemeshState &state, const std::vector<TetId> &cavity)
    {
      double sum = 0;
      for (const TetId t : cavity)
        for (unsigned int i = 0; i < 4; ++i)
          for (unsigned int j = i + 1; j < 4; ++j)
            {
              const Point3 &a = state.points[state.tets[t][i]], &b = state.points[state.tets[t][j]];
              sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
            }
      return sum / (6.0 * std::max<std::size_t>(1, cavity.size()));
    }
  } // namespace

  CavityMesh
  remesh_cavity(const RemeshState &state, const std::vector<TetId> &cavity, const RemeshOptions &options)
  {
    CavityMesh result;
    CavitySurface c = cavity_surface(state, cavity);
    const std::size_t n_points = c.surface.points.size();
    // A moved interface that crosses faces of tets outside the cavity: those
    // tets overlap it, so they join the cavity.
    std::size_t n_crossings = 0;
    for (const TrianglePair &pair : find_self_intersections(c.surface, 4096, n_crossings))
      for (const std::uint32_t k : {pair.first, pair.second})
        if (c.outside[k] != invalid_tet)
          result.grow.push_back(c.outside[k]);
    if (n_crossings > 0)
      {
        result.failure = "the moved surface crosses " + std::to_string(n_crossings) + " faces around the cavity";
        return result;
      }
    // No validate_surface() here: it would repeat the crossing test just
    // made; close_cavity() has made the boundary a manifold, and
    // recover_boundary() refuses coincident points and degenerate triangles
    // itself (caught below, and the cavity grows).
    BoundaryRecovery recovered;
    try
      {
        RecoveryOptions recovery;
        recovery.remesh_locked_points = false; // a failed cavity grows: cheaper
        recovery.deep_flips = DeepFlips::never; // likewise
        recovered = recover_boundary(c.surface, recovery);
      }
    catch (const Error &e)
      {
        result.failure = std::string("the cavity's boundary was refused: ") + e.what();
        return result;
      }
    if (!recovered.report.success)
      {
        result.failure = "recovery of the cavity failed" +
                         (recovered.report.failures.empty() ? std::string() : ": " + recovered.report.failures.front());
        return result;
      }
    if (!map_regions(c, recovered.mesh, result.failure))
      return result;
    // The new tets must fill what the old ones did, counted with their
    // signs (inverted ones negative).  They do not when the motion folded
    // old tets over tets outside the cavity: the cavity's faces then bound
    // a region other than the one its tets stand for, and it must grow.
    double old_volume = 0, new_volume = 0, scale = 0;
    for (const TetId t : cavity)
      {
        const auto &v = state.tets[t];
        const double w = signed_volume(state.points[v[0]], state.points[v[1]], state.points[v[2]], state.points[v[3]]);
        old_volume += w;
        scale += std::abs(w);
      }
    for (const auto &v : recovered.mesh.tets)
      new_volume += signed_volume(recovered.mesh.points[v[0]], recovered.mesh.points[v[1]], recovered.mesh.points[v[2]],
                                  recovered.mesh.points[v[3]]);
    if (std::abs(new_volume - old_volume) > 1e-9 * scale)
      {
        result.failure = "the cavity's faces bound another region than its tets (folded by the motion)";
        return result;
      }
    if (options.refine)
      {
        // Without a size of its own, the cavity keeps the one it had: a
        // mesh refined to size H has a mean edge length of about 0.92 H
        // (measured on a refined box), so H is 1.1 times the old tets' mean.
        MeshRefinementOptions refinement = options.refinement;
        if (refinement.refinement.size <= 0)
          refinement.refinement.size = 1.1 * mean_edge_length(state, cavity);
        refine_mesh(c.surface, recovered.mesh, refinement);
      }
    for (const auto &[key, side] : c.sides)
      result.inner_constraints += side.negative >= 0;
    result.global = std::move(c.global);
    result.new_points.assign(recovered.mesh.points.begin() + n_points, recovered.mesh.points.end());
    result.tets = std::move(recovered.mesh.tets);
    result.regions = std::move(recovered.mesh.regions);
    for (const auto &t : result.tets)
      {
        const auto &p = recovered.mesh.points;
        result.worst_dihedral = std::min(result.worst_dihedral, min_dihedral_angle(p[t[0]], p[t[1]], p[t[2]], p[t[3]]));
      }
    result.ok = true;
    return result;
  }

  std::vector<TetId>
  stitch_cavity(RemeshState &state, const std::vector<TetId> &cavity, const CavityMesh &mesh)
  {
    std::vector<VertexId> old_vertices;
    for (const TetId t : cavity)
      {
        old_vertices.insert(old_vertices.end(), state.tets[t].begin(), state.tets[t].end());
        state.remove_tet(t);
      }
    std::sort(old_vertices.begin(), old_vertices.end());
    old_vertices.erase(std::unique(old_vertices.begin(), old_vertices.end()), old_vertices.end());
    // Free vertices that were inside the cavity only are gone; their ids
    // are reused, highest first, so that volume() stays dense in practice.
    for (auto v = old_vertices.rbegin(); v != old_vertices.rend(); ++v)
      if (*v >= state.n_surface && state.vertex_tets[*v].empty())
        state.free_vertices.push_back(*v);
    std::vector<VertexId> id(mesh.global);
    for (const Point3 &p : mesh.new_points)
      id.push_back(state.add_point(p));
    std::vector<TetId> added;
    for (std::size_t i = 0; i < mesh.tets.size(); ++i)
      {
        const auto &t = mesh.tets[i];
        added.push_back(state.add_tet({id[t[0]], id[t[1]], id[t[2]], id[t[3]]}, mesh.regions[i]));
      }
    return added;
  }
} // namespace intact::remesh
