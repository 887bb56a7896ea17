#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/pinched_vertices.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/relocate_suppressed.h>
#include <intact/recovery/remesh_locked_point.h>
#include <intact/optimization/optimize_mesh.h>
#include <intact/refinement/domain_mesh.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace intact
{
  namespace
  {
    /// Nesting depth of remesh_locked_point() in this thread.
    thread_local unsigned int depth = 0;
    /// Layers a locked point's star grows by, at most (boot.obj needs 5),
    /// and the largest cavity tried.
    constexpr unsigned int max_layers = 5;
    constexpr std::size_t max_cavity = 400;

    struct DepthGuard
    {
      DepthGuard()
      {
        ++depth;
      }
      ~DepthGuard()
      {
        --depth;
      }
    };

    /// Adds the real neighbours of @p cavity's tets across unconstrained faces.
    void
    grow(const TetMesh &mesh, std::vector<TetId> &cavity)
    {
      std::unordered_set<TetId> in(cavity.begin(), cavity.end());
      const std::size_t n = cavity.size();
      for (std::size_t i = 0; i < n; ++i)
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (mesh.flags(cavity[i]) & (TetMesh::constrained_face_0 << f))
              continue;
            const TetId u = tet_of(mesh.neighbor(cavity[i], f));
            if (!mesh.is_ghost(u) && in.insert(u).second)
              cavity.push_back(u);
          }
    }

    /// Adds to @p cavity, around each vertex where its boundary is pinched,
    /// the tets it can reach around that vertex across unconstrained faces
    /// (its sector of the vertex's star: a constraint is never swallowed).
    void
    close_pinches(const TetMesh &mesh, std::vector<TetId> &cavity)
    {
      for (unsigned int round = 0; round < 4; ++round)
        {
          std::unordered_set<TetId> in(cavity.begin(), cavity.end());
          std::vector<std::array<VertexId, 3>> faces;
          for (const TetId t : cavity)
            for (unsigned int f = 0; f < 4; ++f)
              if (!in.count(tet_of(mesh.neighbor(t, f))))
                {
                  const auto v = mesh.tet(t);
                  faces.push_back({v[(f + 1) % 4], v[(f + 2) % 4], v[(f + 3) % 4]});
                }
          const std::vector<VertexId> pinched = pinched_vertices(faces);
          if (pinched.empty())
            return;
          for (const VertexId v : pinched)
            for (std::size_t i = 0; i < cavity.size(); ++i)
              {
                const TetId t = cavity[i];
                const unsigned int k = mesh.local_index(t, v);
                if (k == 4)
                  continue;
                for (unsigned int f = 0; f < 4; ++f)
                  {
                    if (f == k || (mesh.flags(t) & (TetMesh::constrained_face_0 << f)))
                      continue;
                    const TetId u = tet_of(mesh.neighbor(t, f));
                    if (!mesh.is_ghost(u) && in.insert(u).second)
                      cavity.push_back(u);
                  }
              }
        }
    }

    /// The boundary faces of @p cavity as a surface in local ids
    /// (@p global: local to mesh ids, @p local the other way).
    void
    cavity_surface(const TetMesh &mesh, const std::vector<TetId> &cavity, SurfaceMesh &surface,
                   std::vector<VertexId> &global, std::unordered_map<VertexId, VertexId> &local)
    {
      const std::unordered_set<TetId> in(cavity.begin(), cavity.end());
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (in.count(tet_of(mesh.neighbor(t, f))))
              continue;
            const auto tv = mesh.tet(t);
            std::array<VertexId, 3> tri{};
            for (unsigned int j = 0, k = 0; j < 4; ++j)
              if (j != f)
                tri[k++] = tv[j];
            for (VertexId &x : tri)
              {
                const auto [it, fresh] = local.emplace(x, static_cast<VertexId>(global.size()));
                if (fresh)
                  {
                    global.push_back(x);
                    surface.points.push_back(mesh.point(x));
                  }
                x = it->second;
              }
            surface.triangles.push_back(tri);
            surface.tags.push_back(0);
          }
    }

    /// One attempt on @p cavity; true if it was replaced.
    bool
    try_cavity(TetMesh &mesh, const BoundaryConstraints &bc, const std::vector<TetId> &cavity,
               std::vector<VertexId> &removed)
    {
      SurfaceMesh surface;
      std::vector<VertexId> global;
      std::unordered_map<VertexId, VertexId> local;
      cavity_surface(mesh, cavity, surface, global, local);
      // Only Steiner points may go (v, and suppressed ones near it): an
      // input vertex strictly inside would be lost.
      std::vector<VertexId> inside;
      for (const TetId t : cavity)
        for (const VertexId x : mesh.tet(t))
          if (!local.count(x))
            {
              if (!bc.steiner_of_vertex.count(x))
                return false;
              inside.push_back(x);
            }
      std::sort(inside.begin(), inside.end());
      inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
      // The cavity's faces are mostly faces of the mesh, not planes of
      // the input: the paper's flips, without plane flips, which measured
      // slower here (oblong.off's edge suppression 22 s -> 132 s with them).
      RecoveryOptions options;
      options.plane_flips = false;
      // One cavity is tried per layer, and runs are many: no third and
      // fourth route (corpus loop 206 s with them, part.off 125 s).
      options.deep_flips = DeepFlips::never;
      options.planar_patches = PlanarPatches::never;
      options.suppression_retries = 0;
      // A cavity that needs many Steiner points is hopeless here: the ones
      // that finish on the corpus took at most 5 on edges and 11 on faces,
      // and a failing one spent 1.8 s suppressing 141 (part.off).
      options.max_steiner_per_edge = 4;
      options.max_steiner_per_facet = 16;
      BoundaryRecovery r;
      try
        {
          r = recover_boundary(surface, options);
        }
      catch (const Error &)
        {
          return false;
        }
      if (!r.report.success || r.report.regions != 1)
        return false;
      // The fresh mesh may join four nearly coplanar vertices of the
      // cavity's boundary (CAD faces): the optimisation of issue 6 opens
      // such caps by inserting a point into them.  One round of it, with
      // no refinement and no polish, is enough for that; the rest was
      // most of the cost (part.off 0.42 s -> 0.23 s, the corpus's other
      // models the same) and is the outer --refine's job.
      DomainMesh domain = make_domain_mesh(surface, r.mesh);
      OptimizationOptions open_caps;
      open_caps.rounds = 1;
      open_caps.polish = false;
      optimize_mesh(domain, open_caps);
      r.mesh = extract_volume_mesh(domain);
      double old_volume = 0, new_volume = 0;
      for (const TetId t : cavity)
        {
          const auto x = mesh.tet(t);
          old_volume += signed_volume(mesh.point(x[0]), mesh.point(x[1]), mesh.point(x[2]), mesh.point(x[3]));
        }
      const auto &p = r.mesh.points;
      for (const auto &t : r.mesh.tets)
        {
          if (gamma_quality(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < min_relocated_quality)
            return false;
          new_volume += signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
        }
      if (std::abs(new_volume - old_volume) > 1e-9 * std::abs(old_volume))
        return false;
      std::vector<std::array<VertexId, 4>> fresh;
      std::vector<VertexId> id = global;
      const std::vector<Point3> added(p.begin() + global.size(), p.end());
      std::vector<FaceRef> outside;
      std::vector<std::array<VertexId, 3>> faces;
      std::vector<std::array<VertexId, 2>> edges;
      record_cavity(mesh, cavity, outside, faces, edges);
      // The new points will get the next vertex ids; the pairing is checked
      // with those first, so that a refusal adds nothing.
      const VertexId base = static_cast<VertexId>(mesh.n_vertices());
      for (std::size_t i = 0; i < added.size(); ++i)
        id.push_back(base + static_cast<VertexId>(i));
      for (const auto &t : r.mesh.tets)
        fresh.push_back({id[t[0]], id[t[1]], id[t[2]], id[t[3]]});
      if (!cavity_pairs_up(mesh, fresh, outside))
        return false;
      for (const Point3 &q : added)
        mesh.add_vertex(q);
      replace_cavity(mesh, cavity, fresh, outside, faces, edges);
      // The vertices that were strictly inside (v among them) are gone.
      for (const VertexId x : inside)
        mesh.set_vertex_tet(x, invalid_tet);
      removed = std::move(inside);
      return true;
    }
  } // namespace

  bool
  remesh_locked_point(TetMesh &mesh, const BoundaryConstraints &bc, const VertexId v, std::vector<VertexId> &removed)
  {
    if (depth > 0)
      return false;
    const DepthGuard guard;
    std::vector<TetId> cavity;
    collect_vertex_star(mesh, v, cavity);
    for (unsigned int layers = 1; layers <= max_layers; ++layers)
      {
        grow(mesh, cavity);
        close_pinches(mesh, cavity);
        if (cavity.size() > max_cavity)
          return false;
        if (try_cavity(mesh, bc, cavity, removed))
          return true;
      }
    return false;
  }
} // namespace intact
