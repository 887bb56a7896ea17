#include <intact/mesh/vertex_star.h>
#include <intact/optimization/climb_after_neighbour.h>
#include <intact/optimization/climb_vertex.h>
#include <intact/optimization/improve_by_flips.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/raise_worst_tets.h>
#include <intact/optimization/relocate_in_cavity.h>

#include "base/assert.h"
#include "optimization/tet_angle.h"

#include <array>
#include <optional>
#include <queue>
#include <tuple>

namespace intact
{
  namespace
  {
    /// A tet as it was when queued: its cosine (largest first) and vertices.
    using Entry = std::tuple<double, TetId, std::array<VertexId, 4>>;
    using Queue = std::priority_queue<Entry>;

    /// The tets around @p v, in @p star (cleared first).
    void
    collect_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star)
    {
      star.clear();
      collect_vertex_star(mesh, v, star);
    }

    /// Is @p e the tet now in its slot, with the shape it was queued with?
    bool
    current(const TetMesh &mesh, const Entry &e)
    {
      const TetId t = std::get<1>(e);
      if (mesh.is_deleted(t) || mesh.is_ghost(t))
        return false;
      const VertexId *v = mesh.vertices(t);
      const auto &w = std::get<2>(e);
      return v[0] == w[0] && v[1] == w[1] && v[2] == w[2] && v[3] == w[3] &&
             internal::tet_min_dihedral_cosine(mesh, t) == std::get<0>(e);
    }

    /// Tet @p t as an entry, if it is below the bound (of cosine @p cos_bound).
    std::optional<Entry>
    entry_if_poor(const TetMesh &mesh, const TetId t, const double cos_bound)
    {
      const double c = internal::tet_min_dihedral_cosine(mesh, t);
      if (!(c > cos_bound))
        return std::nullopt;
      const VertexId *v = mesh.vertices(t);
      return Entry{c, t, {v[0], v[1], v[2], v[3]}};
    }

    /// The angle of the queue's first current entry, stale ones dropped; @p bound if none.
    double
    worst_in(const TetMesh &mesh, Queue &queue, const double bound)
    {
      while (!queue.empty() && !current(mesh, queue.top()))
        queue.pop();
      return queue.empty() ? bound : dihedral_degrees(std::get<0>(queue.top()));
    }

    /**
     * One change that raises tet @p t: a free vertex climbs, else a free
     * vertex climbs after a neighbour (climb_after_neighbour()), else a flip,
     * else a point goes in, else a free vertex moves to a larger cavity and
     * climbs there.  @p changed gets the tets made or moved.
     */
    bool
    help_tet(DomainMesh &domain, const TetId t, FeasibleRegionSolver &solver, std::vector<TetId> &changed,
             EdgeRing &ring, WorstTetsReport &report)
    {
      TetMesh &mesh = domain.mesh;
      const std::array<VertexId, 4> v{mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2), mesh.vertex(t, 3)};
      unsigned int fixed = 0;
      for (const VertexId u : v)
        if (u < domain.n_fixed)
          ++fixed;
        else if (climb_vertex(mesh, u, changed)) // which leaves u's star in changed
          {
            ++report.climbed;
            return true;
          }
      for (const VertexId u : v)
        if (u >= domain.n_fixed && climb_after_neighbour(mesh, u, t, domain.n_fixed, changed))
          {
            ++report.climbed_after_neighbour;
            return true;
          }
      if (improve_tet_by_flips(mesh, t, ring, nullptr, &changed) != TetFlip::none)
        {
          ++report.flipped;
          return true;
        }
      const VertexId added = remove_by_insertion(mesh, t, solver, fixed == 4);
      if (added != invalid_vertex)
        {
          ++report.inserted;
          collect_star(mesh, added, changed);
          return true;
        }
      for (const VertexId u : v)
        if (u >= domain.n_fixed && relocate_in_cavity(mesh, u, solver, changed, true))
          {
            ++report.relocated;
            collect_star(mesh, u, changed);
            return true;
          }
      return false;
    }
  } // namespace

  WorstTetsReport
  raise_worst_tets(DomainMesh &domain, const double dihedral_bound, FeasibleRegionSolver &solver,
                   const std::size_t max_changes)
  {
    WorstTetsReport report;
    TetMesh &mesh = domain.mesh;
    const double cos_bound = internal::cosine_of_degrees(dihedral_bound);
    // The first scan tests every tet without square roots first
    // (has_dihedral_below()), with a bound a little lower than the step's so
    // that it passes every tet entry_if_poor() takes: the step runs after
    // each polish (OptimizationOptions::worst_tet_passes), on a mesh of
    // which few tets are poor.
    const double cos_screen = cos_bound - 1e-12;
    std::vector<Entry> poor;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      {
        if (mesh.is_deleted(t) || mesh.is_ghost(t) ||
            (cos_screen > 0 && !internal::tet_dihedral_below(mesh, t, cos_screen)))
          continue;
        if (const auto e = entry_if_poor(mesh, t, cos_bound))
          poor.push_back(*e);
      }
    Queue queue(std::less<Entry>(), std::move(poor)); // one make_heap
    report.worst_before = worst_in(mesh, queue, dihedral_bound);
    std::vector<TetId> changed;
    EdgeRing ring;
    std::size_t changes = 0;
    while (!queue.empty() && changes < max_changes)
      {
        const Entry top = queue.top();
        queue.pop();
        if (!current(mesh, top))
          continue; // changed since, and queued again as it is now
        if (!help_tet(domain, std::get<1>(top), solver, changed, ring, report))
          {
            queue.push(top); // the worst, as it stays
            report.stopped_at = std::get<2>(top);
            break;
          }
        ++changes;
        Assert(internal::worst_min_dihedral(mesh, changed) > dihedral_degrees(std::get<0>(top)),
               dealii::ExcMessage("a change of raise_worst_tets() must raise the worst angle of what it touches"));
        for (const TetId t : changed)
          if (!mesh.is_ghost(t))
            if (const auto e = entry_if_poor(mesh, t, cos_bound))
              queue.push(*e);
      }
    domain.vertex_size.resize(mesh.n_vertices(), 0.0);
    report.worst_after = worst_in(mesh, queue, dihedral_bound);
    return report;
  }
} // namespace intact
