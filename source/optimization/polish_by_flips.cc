#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/optimization/mesh_changes.h>
#include <intact/optimization/polish_by_flips.h>
#include <intact/recovery/remove_edge.h>

#include "optimization/tet_angle.h"

#include <algorithm>

namespace intact
{
  namespace
  {
    constexpr double poor_gamma = 0.5;

    double
    tet_gamma(const TetMesh &mesh, const TetId t)
    {
      const VertexId *v = mesh.vertices(t);
      return gamma_quality(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
    }

    /// Removes edge @p e of @p t if that improves its ring (see polish_by_flips()).
    bool
    polish_edge(TetMesh &mesh, const TetId t, const unsigned int e, EdgeRing &ring)
    {
      if (is_edge_constrained(mesh, t, e) || collect_edge_ring(mesh, t, e, ring, 4) != EdgeRingStatus::complete)
        return false;
      double worst_gamma = 1, sum = 0;
      for (const TetId u : ring.tets)
        {
          const double g = tet_gamma(mesh, u);
          worst_gamma = std::min(worst_gamma, g);
          sum += g;
        }
      const double worst_angle = internal::worst_min_dihedral(mesh, ring.tets);
      mesh.begin_journal();
      const EdgeRemovalResult r = remove_edge(mesh, ring, worst_gamma, false, QualityMeasure::gamma);
      if (r.status != FlipStatus::done)
        {
          mesh.end_journal(); // nothing changed
          return false;
        }
      double new_sum = 0;
      for (const TetId u : r.tets)
        new_sum += tet_gamma(mesh, u);
      if (internal::worst_min_dihedral(mesh, r.tets) >= worst_angle &&
          new_sum * ring.tets.size() >= sum * r.tets.size())
        {
          mesh.end_journal();
          return true;
        }
      mesh.rollback();
      return false;
    }
  } // namespace

  std::size_t
  polish_by_flips(TetMesh &mesh, const std::vector<char> *active)
  {
    std::size_t done = 0;
    EdgeRing ring;
    const TetId n = static_cast<TetId>(mesh.n_tet_slots());
    for (TetId t = 0; t < n; ++t)
      {
        if (mesh.is_deleted(t) || mesh.is_ghost(t) || (active && !has_touched_vertex(mesh, t, *active)) ||
            tet_gamma(mesh, t) > poor_gamma)
          continue;
        for (unsigned int e = 0; e < 6; ++e)
          if (polish_edge(mesh, t, e, ring))
            {
              ++done;
              break;
            }
      }
    return done;
  }
} // namespace intact
