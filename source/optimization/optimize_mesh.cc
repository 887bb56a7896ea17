#include <intact/geometry/quality.h>
#include <intact/optimization/improve_by_flips.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/mesh_changes.h>
#include <intact/optimization/optimize_mesh.h>
#include <intact/optimization/polish_by_flips.h>
#include <intact/optimization/raise_worst_tets.h>
#include <intact/optimization/relocate_in_cavity.h>
#include <intact/optimization/smooth_vertex.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/relocate_suppressed.h>
#include <intact/relocation/star.h>

#include "base/assert.h"
#include "optimization/tet_angle.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <set>

namespace intact
{
  namespace
  {
    /// Free vertices of the tets below the bound, one of @p cache's two,
    /// sorted, without repeats; only those set in @p touched.
    std::vector<VertexId>
    free_vertices_of_poor_tets(const DomainMesh &domain, const double bound, const std::vector<char> &touched,
                               PoorTetCache &cache)
    {
      const unsigned int k = cache.index_of(bound);
      Assert(k < 2, dealii::ExcMessage("optimize_mesh() caches both of its bounds"));
      const TetMesh &mesh = domain.mesh;
      std::vector<VertexId> vertices;
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        {
          if (mesh.is_deleted(t) || mesh.is_ghost(t) || !has_touched_vertex(mesh, t, touched))
            continue;
          if (!cache.below(mesh, t, k))
            continue;
          const VertexId *v = mesh.vertices(t);
          for (unsigned int i = 0; i < 4; ++i)
            if (v[i] >= domain.n_fixed && (v[i] >= touched.size() || touched[v[i]]))
              vertices.push_back(v[i]);
        }
      std::sort(vertices.begin(), vertices.end());
      vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
      return vertices;
    }

    /**
     * Poor tets of three or four boundary vertices: little or nothing to
     * smooth, so a point goes in (remove_by_insertion()).  A tet of four is
     * poor below @p bound, a tet of three, whose free vertex the smoothing
     * moves, only below @p bound_free.  Only tets with a vertex set in
     * @p active; the number of points put in.
     */
    std::size_t
    insert_in_poor_boundary_tets(DomainMesh &domain, const double bound, const double bound_free,
                                 const std::vector<char> &active, FeasibleRegionSolver &solver,
                                 std::set<std::array<VertexId, 4>> &refused)
    {
      std::size_t inserted = 0;
      const double cos_bound = internal::cosine_of_degrees(bound);
      const double cos_bound_free = internal::cosine_of_degrees(std::min(bound, bound_free));
      const TetId n_slots = static_cast<TetId>(domain.mesh.n_tet_slots());
      for (TetId t = 0; t < n_slots; ++t)
        {
          const TetMesh &mesh = domain.mesh;
          if (mesh.is_deleted(t) || mesh.is_ghost(t) || !has_touched_vertex(mesh, t, active))
            continue;
          const VertexId *v = mesh.vertices(t);
          const unsigned int fixed =
            (v[0] < domain.n_fixed) + (v[1] < domain.n_fixed) + (v[2] < domain.n_fixed) + (v[3] < domain.n_fixed);
          if (fixed < 3 || !internal::tet_dihedral_below(mesh, t, fixed == 4 ? cos_bound : cos_bound_free))
            continue;
          // A tet of fixed vertices whose cavities admitted no point is
          // not tried again while it exists unchanged: the LPs on grown
          // cavities are the optimisation's largest cost (hammer.obj).
          std::array<VertexId, 4> key{v[0], v[1], v[2], v[3]};
          std::sort(key.begin(), key.end());
          if (refused.count(key))
            continue;
          if (remove_by_insertion(domain.mesh, t, solver, fixed == 4) != invalid_vertex)
            ++inserted;
          else
            refused.insert(key);
        }
      return inserted;
    }

    /**
     * collapse_point() of the free vertex @p v when the cone beats its
     * star's worst gamma-quality and has no dihedral angle sharper than the
     * star's sharpest; else the mesh is left as it was.  The gamma test
     * alone let a collapse lower the mesh's worst angle (spool.off: 2.145
     * to 1.814 degrees in the fourth round, doc/quality.md, session 18);
     * every other step of the optimisation judges by the worst angle.
     */
    bool
    collapse_if_no_sharper(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch)
    {
      // A free vertex is on no ghost: the ghosts' faces are input triangles.
      const StarBoundary star = star_boundary(mesh, v, scratch);
      const Point3 here = mesh.point(v);
      const double floor = min_dihedral(star, here);
      mesh.begin_journal();
      const Collapse c = collapse_point(mesh, v, 0, min_quality(star, here));
      if (!c.done)
        {
          mesh.end_journal(); // nothing changed
          return false;
        }
      // The new tets: the cone from the vertex collapsed onto over the
      // faces of the star that do not hold it.
      const Point3 &apex = mesh.point(c.onto);
      double sharpest = 180;
      for (const Triangle3 &f : star.faces)
        if (f[0] != apex && f[1] != apex && f[2] != apex)
          sharpest = std::min(sharpest, min_dihedral_angle(f[0], f[1], f[2], apex));
      if (sharpest >= floor)
        {
          mesh.end_journal();
          return true;
        }
      mesh.rollback();
      return false;
    }

    /**
     * A free point still in a sliver after smoothing is trapped (its star
     * has no better position): it leaves, if the cone that fills its star
     * from a neighbour is better than the star (collapse_if_no_sharper()).
     * Not the points refinement placed for a size: beside big boundary
     * faces they are poor by necessity (tests/test_refinement.cc).  A point
     * that cannot leave is moved into its star grown by a layer or two,
     * re-meshed as its cone (relocate_in_cavity()).  Only points set in
     * @p active; counts the points collapsed and moved.
     */
    std::array<std::size_t, 2>
    collapse_trapped_points(DomainMesh &domain, const OptimizationOptions &options, const std::vector<char> &active,
                            std::vector<TetId> &scratch, FeasibleRegionSolver &solver, PoorTetCache &cache)
    {
      std::array<std::size_t, 2> done{0, 0};
      for (const VertexId v : free_vertices_of_poor_tets(domain, options.collapse_bound, active, cache))
        {
          if (domain.mesh.vertex_tet(v) == invalid_tet)
            continue;
          if ((v < domain.n_recovered || options.collapse_refinement_points) &&
              collapse_if_no_sharper(domain.mesh, v, scratch))
            {
              ++done[0];
              continue;
            }
          done[1] += relocate_in_cavity(domain.mesh, v, solver, scratch) ? 1 : 0;
        }
      return done;
    }

    /**
     * The vertices of the real tets whose smallest dihedral angle is below
     * @p degrees, as flags.  The extra rounds look only at them: their aim
     * is the mesh's worst angle, and the steps on tets far above it, which
     * the regular rounds made as good as they could, cost time there
     * without raising it (doc/quality.md, session 20).
     */
    std::vector<char>
    vertices_of_tets_below(const TetMesh &mesh, const double degrees)
    {
      const double c = internal::cosine_of_degrees(degrees);
      std::vector<char> flags(mesh.n_vertices(), 0);
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        if (!mesh.is_deleted(t) && !mesh.is_ghost(t) && internal::tet_dihedral_below(mesh, t, c))
          for (unsigned int i = 0; i < 4; ++i)
            flags[mesh.vertex(t, i)] = 1;
      return flags;
    }

    /**
     * raise_worst_tets(), then polish_by_flips(), then both again up to
     * options.worst_tet_passes times while raise_worst_tets() raises the
     * worst angle by 0.01 degrees or more; the counts and times go to
     * @p report.
     */
    void
    last_steps(DomainMesh &domain, const OptimizationOptions &options, FeasibleRegionSolver &solver,
               OptimizationReport &report)
    {
      constexpr double min_pass_gain = 0.01;
      // After the first pass, the polish looks only where the pass changed
      // the mesh: the rest it swept already, unchanged since.  A pass
      // follows only if the polish touched the tet that stopped the pass
      // before: where it did not, that tet would stop it again at once,
      // after the step's costliest tries (the insertion's and the
      // relocation's LPs).  Without the step, nothing stops it: one polish.
      MeshChanges changes;
      std::vector<char> touched;
      WorstTetsReport w;
      const unsigned int passes = options.polish ? options.worst_tet_passes : 0;
      for (unsigned int pass = 0; pass <= passes; ++pass)
        {
          bool raised = false;
          if (pass > 0)
            {
              touched.assign(domain.mesh.n_vertices(), 0);
              changes.mark_touched(domain.mesh, touched);
              const auto &s = w.stopped_at;
              if (s[0] == invalid_vertex || !(touched[s[0]] || touched[s[1]] || touched[s[2]] || touched[s[3]]))
                break;
              changes.snapshot(domain.mesh);
            }
          if (options.worst_tet_changes > 0)
            {
              const auto start = std::chrono::steady_clock::now();
              w = raise_worst_tets(domain, options.dihedral_bound, solver, options.worst_tet_changes);
              report.worst_climbed += w.climbed;
              report.worst_climbed_after_neighbour += w.climbed_after_neighbour;
              report.worst_flipped += w.flipped;
              report.worst_inserted += w.inserted;
              report.worst_relocated += w.relocated;
              report.seconds_worst += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              raised = w.worst_after >= w.worst_before + min_pass_gain;
            }
          if (pass > 0 && !raised)
            break; // the polish after the last pass that raised it is done
          report.worst_tet_passes += pass > 0;
          if (options.polish)
            {
              const auto start = std::chrono::steady_clock::now();
              if (pass > 0)
                {
                  touched.assign(domain.mesh.n_vertices(), 0);
                  changes.mark_touched(domain.mesh, touched);
                }
              changes.snapshot(domain.mesh);
              report.polish_flips += polish_by_flips(domain.mesh, pass > 0 ? &touched : nullptr);
              report.seconds_polish += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
        }
    }

    /// The rounds, the last steps and the polish at options.dihedral_bound.
    OptimizationReport
    optimize_at_bound(DomainMesh &domain, const OptimizationOptions &options)
    {
      OptimizationReport report;
      std::vector<TetId> scratch;
      FeasibleRegionSolver solver(FeasibleRegionSolver::Method::active_set);
      std::set<std::array<VertexId, 4>> refused;
      PoorTetCache cache({options.dihedral_bound, options.collapse_bound});
      std::vector<TetId> changed_slots;
      // The worklist: touched[s][v] is set while the neighbourhood of v has
      // changed since step s last ran (flips, insertion, smoothing, collapse).
      // A step looks only at what is set, and what it skips would get the
      // answer it got last time, so the mesh is the one full sweeps make.
      enum Step : unsigned int { flip_step, insertion_step, smoothing_step, collapse_step, n_steps };
      std::array<std::vector<char>, n_steps> touched;
      for (auto &t : touched)
        t.assign(domain.mesh.n_vertices(), 1);
      MeshChanges changes;
      // Runs @p step: clears its worklist, and sets what it changed in every one.
      std::array<double *, n_steps> seconds{&report.seconds_flips, &report.seconds_insertion,
                                             &report.seconds_smoothing, &report.seconds_collapse};
      // In the extra rounds, the vertices a step may look at (else empty: all),
      // and those made since the focus was taken: points put into poor tets.
      std::vector<char> focus, focused;
      auto run = [&](const Step step, const auto &work) {
        const auto start = std::chrono::steady_clock::now();
        changes.snapshot(domain.mesh);
        std::size_t done = 0;
        if (focus.empty())
          {
            done = work(touched[step]);
            std::fill(touched[step].begin(), touched[step].end(), 0);
          }
        else
          {
            // What the focus hides stays set, for a later round that looks at it.
            std::vector<char> &t = touched[step];
            focused.assign(t.size(), 0);
            for (std::size_t v = 0; v < t.size(); ++v)
              focused[v] = t[v] && (v >= focus.size() || focus[v]);
            done = work(focused);
            for (std::size_t v = 0; v < t.size(); ++v)
              if (focused[v])
                t[v] = 0;
          }
        if (done > 0)
          {
            std::vector<char> changed;
            changed_slots.clear();
            changes.mark_touched(domain.mesh, changed, &changed_slots);
            for (const TetId t : changed_slots)
              cache.forget(t);
            for (auto &t : touched)
              {
                t.resize(changed.size(), 0);
                for (std::size_t v = 0; v < changed.size(); ++v)
                  t[v] |= changed[v];
              }
          }
        *seconds[step] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return done;
      };
      double worst = 0;
      for (unsigned int round = 0; round < options.rounds + options.extra_rounds; ++round)
        {
          if (options.extra_rounds > 0 && round + 1 >= options.rounds)
            {
              // Past the regular rounds only while the round before raised
              // the worst angle: helmet.off still gained in a fifth round.
              const double now = internal::mesh_worst_min_dihedral(domain.mesh);
              if (round >= options.rounds && !(now > worst))
                break;
              worst = now;
              if (round >= options.rounds)
                focus = vertices_of_tets_below(domain.mesh, std::min(options.dihedral_bound, 3 * worst));
            }
          ++report.rounds;
          FlipImprovement flips;
          run(flip_step, [&](const std::vector<char> &active) {
            flips = improve_by_flips(domain.mesh, options.dihedral_bound, &active, &cache);
            return flips.edge_removals + flips.flips_23;
          });
          report.edge_removals += flips.edge_removals;
          report.flips_23 += flips.flips_23;
          const std::size_t inserted = run(insertion_step, [&](const std::vector<char> &active) {
            return insert_in_poor_boundary_tets(domain, options.dihedral_bound, options.insertion_bound_free_vertex,
                                                active, solver, refused);
          });
          domain.vertex_size.resize(domain.mesh.n_vertices(), 0.0);
          report.inserted += inserted;
          std::size_t moved = run(smoothing_step, [&](const std::vector<char> &active) {
            std::size_t n = 0;
            for (const VertexId v : free_vertices_of_poor_tets(domain, options.dihedral_bound, active, cache))
              n += smooth_vertex(domain.mesh, v, scratch, solver) ? 1 : 0;
            return n;
          });
          report.smoothed += moved;
          std::array<std::size_t, 2> trapped{0, 0};
          const std::size_t collapsed = run(collapse_step, [&](const std::vector<char> &active) {
            trapped = collapse_trapped_points(domain, options, active, scratch, solver, cache);
            return trapped[0] + trapped[1];
          });
          report.collapsed += trapped[0];
          report.relocated_in_cavity += trapped[1];
          moved += collapsed;
          if (moved == 0 && inserted == 0 && flips.edge_removals == 0 && flips.flips_23 == 0)
            break;
        }
      last_steps(domain, options, solver, report);
      return report;
    }

    /// Adds the times of a raised run @p stage to @p total, and its counts if it was @p kept.
    void
    add_stage(OptimizationReport &total, const OptimizationReport &stage, const bool kept)
    {
      for (auto member : {&OptimizationReport::seconds_flips, &OptimizationReport::seconds_insertion,
                          &OptimizationReport::seconds_smoothing, &OptimizationReport::seconds_collapse,
                          &OptimizationReport::seconds_worst, &OptimizationReport::seconds_polish})
        total.*member += stage.*member;
      if (!kept)
        return;
      for (auto member : {&OptimizationReport::edge_removals, &OptimizationReport::flips_23,
                          &OptimizationReport::smoothed, &OptimizationReport::rounds, &OptimizationReport::inserted,
                          &OptimizationReport::collapsed, &OptimizationReport::relocated_in_cavity,
                          &OptimizationReport::worst_climbed, &OptimizationReport::worst_climbed_after_neighbour,
                          &OptimizationReport::worst_flipped,
                          &OptimizationReport::worst_inserted, &OptimizationReport::worst_relocated,
                          &OptimizationReport::polish_flips, &OptimizationReport::worst_tet_passes})
        total.*member += stage.*member;
    }
  } // namespace

  OptimizationReport
  optimize_mesh(DomainMesh &domain, const OptimizationOptions &options)
  {
    OptimizationReport report = optimize_at_bound(domain, options);
    // The runs at a raised bound (OptimizationOptions::raise_step).  The
    // mean gamma is a condition too, so that both figures by which users
    // compare meshes only rise: on the cube a run took the worst angle from
    // 35.3 to 45 degrees but the mean gamma from 0.6656 to 0.6651.
    constexpr double min_stage_gain = 0.01;
    if (options.raise_step <= 0)
      return report;
    double worst = internal::mesh_worst_min_dihedral(domain.mesh);
    if (!(worst >= options.dihedral_bound))
      return report;
    double mean_gamma = internal::mesh_mean_gamma(domain.mesh);
    OptimizationOptions raised = options;
    while (worst + options.raise_step <= options.raise_up_to)
      {
        DomainMesh before = domain;
        raised.dihedral_bound = worst + options.raise_step;
        const OptimizationReport stage = optimize_at_bound(domain, raised);
        const double now = internal::mesh_worst_min_dihedral(domain.mesh);
        const double gamma_now = internal::mesh_mean_gamma(domain.mesh);
        const bool kept = now >= worst + min_stage_gain && gamma_now >= mean_gamma;
        add_stage(report, stage, kept);
        if (!kept)
          {
            domain = std::move(before);
            break;
          }
        ++report.raised_stages;
        worst = now;
        mean_gamma = gamma_now;
      }
    return report;
  }
} // namespace intact
