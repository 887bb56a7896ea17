#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_edge_by_volume_point.h>

#include "recovery/segment_crossing.h"

#include <algorithm>
#include <optional>

namespace intact
{
  namespace
  {
    using tet_numbering::face_vertex;

    /// Does the line through u and v pass through the closed triangle (a, b, c)?
    bool
    line_through_triangle(const Point3 &u, const Point3 &v, const Point3 &a, const Point3 &b, const Point3 &c)
    {
      const int s1 = orient3d(u, v, a, b), s2 = orient3d(u, v, b, c), s3 = orient3d(u, v, c, a);
      return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
    }

    /**
     * The real tets that segment u-v crosses on leaving u, in order, at
     * most @p n.  The walk stops early where the segment runs into an edge
     * or a vertex, or reaches v: the candidates only need to be near.
     */
    std::vector<TetId>
    crossed_tets(TetMesh &mesh, const VertexId u, const VertexId v, const unsigned int n)
    {
      std::vector<TetId> star, tets;
      collect_vertex_star(mesh, u, star);
      const internal::Crossing c = internal::find_crossing(mesh, u, v, star);
      if (c.tet == invalid_tet)
        return tets;
      tets.push_back(c.tet);
      if (c.n_zero > 0)
        return tets;
      const Point3 &pu = mesh.point(u), &pv = mesh.point(v);
      FaceRef entry = mesh.neighbor(c.tet, c.face);
      while (tets.size() < n)
        {
          const TetId t = tet_of(entry);
          if (mesh.is_ghost(t))
            break;
          tets.push_back(t);
          const VertexId *w = mesh.vertices(t);
          if (w[0] == v || w[1] == v || w[2] == v || w[3] == v)
            break;
          unsigned int exit = 4;
          for (unsigned int f = 0; f < 4 && exit == 4; ++f)
            {
              if (f == face_of(entry) || internal::orient_replacing(mesh, t, f, pv) >= 0)
                continue; // v is not beyond face f
              const auto &fv = face_vertex[f];
              if (line_through_triangle(pu, pv, mesh.point(w[fv[0]]), mesh.point(w[fv[1]]), mesh.point(w[fv[2]])))
                exit = f;
            }
          if (exit == 4)
            break;
          entry = mesh.neighbor(t, exit);
        }
      return tets;
    }

    /// The centroid of real tet @p t if it lies strictly inside t.
    std::optional<Point3>
    centroid_inside(const TetMesh &mesh, const TetId t)
    {
      Point3 c{0, 0, 0};
      for (unsigned int i = 0; i < 4; ++i)
        for (unsigned int d = 0; d < 3; ++d)
          c[d] += 0.25 * mesh.point(mesh.vertex(t, i))[d];
      for (unsigned int f = 0; f < 4; ++f)
        if (internal::orient_replacing(mesh, t, f, c) <= 0)
          return std::nullopt;
      return c;
    }

    /// Does @p p lie on one of @p triangles?  A box test first, in doubles
    /// (exact: a point outside a triangle's box is not on it), then the
    /// exact test.
    bool
    on_any(const std::vector<std::array<Point3, 3>> &triangles, const Point3 &p)
    {
      for (const auto &t : triangles)
        {
          bool outside = false;
          for (unsigned int d = 0; d < 3 && !outside; ++d)
            outside = p[d] < std::min({t[0][d], t[1][d], t[2][d]}) || p[d] > std::max({t[0][d], t[1][d], t[2][d]});
          if (!outside && on_closed_triangle(t[0], t[1], t[2], p))
            return true;
        }
      return false;
    }
  } // namespace

  VolumePointRecovery
  recover_edge_by_volume_point(TetMesh &mesh, const VertexId u, const VertexId v,
                               const std::vector<std::array<Point3, 3>> &forbidden, InsertWorkspace &workspace,
                               const VolumePointLimits &limits)
  {
    VolumePointRecovery result;
    // The flips stop at the first crossing from one end or the other:
    // the candidates alternate between the two ends, nearest first.
    const std::vector<TetId> from_u = crossed_tets(mesh, u, v, limits.tets_per_end),
                             from_v = crossed_tets(mesh, v, u, limits.tets_per_end);
    std::vector<std::pair<Point3, TetId>> candidates;
    for (std::size_t i = 0; i < std::max(from_u.size(), from_v.size()); ++i)
      for (const auto *side : {&from_u, &from_v})
        if (i < side->size())
          if (const auto c = centroid_inside(mesh, (*side)[i]))
            candidates.emplace_back(*c, (*side)[i]);
    const bool respected = workspace.respect_constraints;
    workspace.respect_constraints = true;
    for (const auto &c : candidates)
      {
        if (on_any(forbidden, c.first))
          continue;
        ++result.tries;
        mesh.begin_journal();
        const VertexId s = mesh.add_vertex(c.first);
        if (insert_point(mesh, s, mesh.vertex_tet(u), workspace).status == InsertResult::Status::inserted &&
            recover_edge_by_flips(mesh, u, v, limits.max_flips).status == EdgeRecovery::Status::recovered)
          {
            mesh.end_journal();
            result.recovered = true;
            result.point = s;
            break;
          }
        mesh.rollback();
      }
    workspace.respect_constraints = respected;
    return result;
  }
} // namespace intact
