#include <intact/geometry/projection.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_edge_by_volume_point.h>

#include "recovery/segment_crossing.h"

#include <algorithm>
#include <optional>

namespace intact
{
  namespace
  {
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
  } // namespace

  VolumePointRecovery
  recover_edge_by_volume_point(TetMesh &mesh, const VertexId u, const VertexId v,
                               const std::vector<std::array<Point3, 3>> &forbidden, InsertWorkspace &workspace,
                               const VolumePointLimits &limits)
  {
    VolumePointRecovery result;
    // The flips stop at the first crossing from one end or the other:
    // the candidates alternate between the two ends, nearest first.
    const auto from_u = internal::walk_segment(mesh, u, v, limits.tets_per_end),
               from_v = internal::walk_segment(mesh, v, u, limits.tets_per_end);
    // A short segment's two walks meet: each tet once (a rolled-back try
    // would fail the same way again).
    std::vector<TetId> seen;
    std::vector<Point3> candidates;
    for (std::size_t i = 0; i < std::max(from_u.size(), from_v.size()); ++i)
      for (const auto *side : {&from_u, &from_v})
        if (i < side->size() && std::find(seen.begin(), seen.end(), (*side)[i].first) == seen.end())
          {
            seen.push_back((*side)[i].first);
            if (const auto c = centroid_inside(mesh, (*side)[i].first))
              candidates.push_back(*c);
          }
    const bool respected = workspace.respect_constraints;
    workspace.respect_constraints = true;
    for (const auto &c : candidates)
      {
        if (on_any_triangle(forbidden, c))
          continue;
        ++result.tries;
        mesh.begin_journal();
        const VertexId s = mesh.add_vertex(c);
        if (insert_point(mesh, s, mesh.vertex_tet(u), workspace).status == InsertResult::Status::inserted &&
            recover_edge_by_flips(mesh, u, v, limits.max_flips, 0, limits.flip_eligibility).status ==
                EdgeRecovery::Status::recovered)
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
