#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_edge_by_volume_point.h>
#include <intact/recovery/remove_segment_point.h>
#include <intact/recovery/remove_vertex_by_flips.h>

#include "base/assert.h"

#include <algorithm>
#include <vector>

namespace intact
{
  namespace
  {
    /// Clears the constraint marks of edges s-u and s-v in every tet of s's star.
    void
    unmark_subsegments(TetMesh &mesh, const std::vector<TetId> &star, const VertexId s, const VertexId u,
                       const VertexId v)
    {
      for (const TetId t : star)
        for (const VertexId w : {u, v})
          if (const unsigned int i = mesh.local_index(t, w); i != 4)
            {
              const unsigned int e = local_edge(mesh.local_index(t, s), i);
              mesh.set_flags(t, mesh.flags(t) & ~std::uint16_t(TetMesh::constrained_edge_0 << e));
            }
    }

    /**
     * The triangles of @p missing whose boxes meet the box of s's star.
     * An edge between two vertices of the star lies in that box, so it can
     * pass through no other: the edge removals test these alone (a scan
     * has thousands of missing triangles, a star tens of edges).
     */
    std::vector<std::array<Point3, 3>>
    near_the_star(const TetMesh &mesh, const std::vector<TetId> &star,
                  const std::vector<std::array<Point3, 3>> &missing)
    {
      Point3 lo = mesh.point(mesh.vertex(star.front(), 0)), hi = lo;
      for (const TetId t : star)
        for (const VertexId x : mesh.tet(t))
          for (unsigned int d = 0; d < 3; ++d)
            lo[d] = std::min(lo[d], mesh.point(x)[d]), hi[d] = std::max(hi[d], mesh.point(x)[d]);
      std::vector<std::array<Point3, 3>> near;
      for (const auto &f : missing)
        {
          bool apart = false;
          for (unsigned int d = 0; d < 3 && !apart; ++d)
            apart = std::max({f[0][d], f[1][d], f[2][d]}) < lo[d] || std::min({f[0][d], f[1][d], f[2][d]}) > hi[d];
          if (!apart)
            near.push_back(f);
        }
      return near;
    }
  } // namespace

  bool
  remove_segment_point(TetMesh &mesh, const VertexId s, const VertexId u, const VertexId v,
                       const std::vector<std::array<Point3, 3>> &missing, InsertWorkspace *workspace,
                       VertexId &volume_point)
  {
    std::vector<TetId> star;
    collect_vertex_star(mesh, s, star);
    if (std::any_of(star.begin(), star.end(), [&](const TetId t) { return mesh.is_ghost(t); }))
      return false;
    const std::vector<std::array<Point3, 3>> near = near_the_star(mesh, star, missing);
    mesh.begin_journal();
    unmark_subsegments(mesh, star, s, u, v);
    const std::array<VertexId, 2> ends{u, v};
    bool whole = false;
    if (remove_vertex_by_flips(mesh, s, ends, &near).done)
      {
        whole = mark_edge_constrained(mesh, u, v, star);
        Assert(whole, dealii::ExcMessage("the collapse onto an end of the edge makes the edge"));
      }
    else if (remove_vertex_by_flips(mesh, s, {}, &near).done)
      {
        whole = recover_edge_by_flips(mesh, u, v, 64, 2, true).status == EdgeRecovery::Status::recovered;
        if (!whole && workspace != nullptr)
          if (const VolumePointRecovery r = recover_edge_by_volume_point(mesh, u, v, missing, *workspace, {});
              r.recovered)
            {
              whole = true;
              volume_point = r.point;
            }
      }
    if (whole)
      mesh.end_journal();
    else
      mesh.rollback();
    return whole;
  }
} // namespace intact
