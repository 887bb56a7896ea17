#include <intact/geometry/quality.h>
#include <intact/optimization/improve_by_flips.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/optimize_mesh.h>
#include <intact/optimization/smooth_vertex.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/relocate_suppressed.h>

#include "optimization/tet_angle.h"

#include <algorithm>
#include <array>
#include <set>

namespace intact
{
  namespace
  {
    /// Free vertices of the tets below the bound, sorted, without repeats.
    std::vector<VertexId>
    free_vertices_of_poor_tets(const DomainMesh &domain, const double bound)
    {
      const TetMesh &mesh = domain.mesh;
      std::vector<VertexId> vertices;
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        {
          if (mesh.is_deleted(t) || mesh.is_ghost(t))
            continue;
          if (!(internal::tet_min_dihedral(mesh, t) < bound))
            continue;
          const VertexId *v = mesh.vertices(t);
          for (unsigned int i = 0; i < 4; ++i)
            if (v[i] >= domain.n_fixed)
              vertices.push_back(v[i]);
        }
      std::sort(vertices.begin(), vertices.end());
      vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
      return vertices;
    }
  } // namespace

  OptimizationReport
  optimize_mesh(DomainMesh &domain, const OptimizationOptions &options)
  {
    OptimizationReport report;
    std::vector<TetId> scratch;
    FeasibleRegionSolver solver;
    std::set<std::array<VertexId, 4>> refused;
    for (unsigned int round = 0; round < options.rounds; ++round)
      {
        ++report.rounds;
        const FlipImprovement flips = improve_by_flips(domain.mesh, options.dihedral_bound);
        report.edge_removals += flips.edge_removals;
        report.flips_23 += flips.flips_23;
        // Poor tets of three or four boundary vertices: little or nothing to
        // smooth, so a point goes in.
        std::size_t inserted = 0;
        const TetId n_slots = static_cast<TetId>(domain.mesh.n_tet_slots());
        for (TetId t = 0; t < n_slots; ++t)
          {
            const TetMesh &mesh = domain.mesh;
            if (mesh.is_deleted(t) || mesh.is_ghost(t))
              continue;
            const VertexId *v = mesh.vertices(t);
            const unsigned int fixed =
              (v[0] < domain.n_fixed) + (v[1] < domain.n_fixed) + (v[2] < domain.n_fixed) + (v[3] < domain.n_fixed);
            if (fixed < 3 || !(internal::tet_min_dihedral(mesh, t) < options.dihedral_bound))
              continue;
            // A tet of fixed vertices whose cavities admitted no point is
            // not tried again while it exists unchanged: the LPs on grown
            // cavities are the optimisation's largest cost (hammer.obj).
            std::array<VertexId, 4> key{v[0], v[1], v[2], v[3]};
            std::sort(key.begin(), key.end());
            if (refused.count(key))
              continue;
            if (remove_by_insertion(domain.mesh, t, solver) != invalid_vertex)
              ++inserted;
            else
              refused.insert(key);
          }
        domain.vertex_size.resize(domain.mesh.n_vertices(), 0.0);
        report.inserted += inserted;
        std::size_t moved = 0;
        for (const VertexId v : free_vertices_of_poor_tets(domain, options.dihedral_bound))
          moved += smooth_vertex(domain.mesh, v, scratch, solver) ? 1 : 0;
        report.smoothed += moved;
        // A free point still in a sliver after smoothing is trapped (its
        // star has no better position): it leaves, if the cone that fills
        // its star from a neighbour is better than the star.  Not the points
        // refinement placed for a size: beside big boundary faces they are
        // poor by necessity (tests/test_refinement.cc).
        std::size_t collapsed = 0;
        for (const VertexId v : free_vertices_of_poor_tets(domain, options.collapse_bound))
          {
            if ((v >= domain.n_recovered && !options.collapse_refinement_points) ||
                domain.mesh.vertex_tet(v) == invalid_tet)
              continue;
            // A free vertex is on no ghost: the ghosts' faces are input triangles.
            const double worst = min_quality(star_boundary(domain.mesh, v, scratch), domain.mesh.point(v));
            if (collapse_point(domain.mesh, v, 0, worst).done)
              ++collapsed;
          }
        report.collapsed += collapsed;
        moved += collapsed;
        if (moved == 0 && inserted == 0 && flips.edge_removals == 0 && flips.flips_23 == 0)
          break;
      }
    return report;
  }
} // namespace intact
