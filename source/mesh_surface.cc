#include <intact/base/exceptions.h>
#include <intact/geometry/bounding_box.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/ray_parity.h>
#include <intact/mesh_surface.h>

#include "mesh_report.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>

namespace intact
{
  namespace
  {
    using Clock = std::chrono::steady_clock;

    double
    seconds_since(const Clock::time_point t)
    {
      return std::chrono::duration<double>(Clock::now() - t).count();
    }

    /// Raised through the recovery's callbacks to stop it once a check failed.
    struct Stopped
    {};

    /// The problems of @p v into @p r, capped at @p max (append_problems()).
    void
    take_problems(MeshResult &r, const SurfaceValidation &v, const std::size_t max)
    {
      SurfaceValidation all{std::move(r.problems), std::move(r.warnings), r.n_problems, r.n_warnings};
      append_problems(all, v, max);
      r.problems = std::move(all.errors), r.warnings = std::move(all.warnings);
      r.n_problems = all.n_errors, r.n_warnings = all.n_warnings;
    }

    /**
     * recover_boundary() while the checks of the triangles run: in turn on
     * one thread, or on a second thread beside the recovery's Delaunay,
     * which needs only the prepared points.  The recovery waits after its
     * Delaunay for check_surface(), and is stopped at its next progress
     * report once a check fails.  A result is kept only for an input that
     * passed both checks, so it never depends on the timing.
     */
    BoundaryRecovery
    recover_while_checking(const SurfaceMesh &surface, RecoveryOptions options, const unsigned int threads,
                           const std::size_t max, SurfaceValidation &checks, SurfaceValidation &crossing)
    {
      // On a small input the checks cost less than a second thread
      // (regular_tetrahedron.off with --refine: 10.4-10.8 ms in turn against
      // 11.1-11.8 ms with the thread; hand.off, 2,390 triangles: 119-127 ms
      // in turn, 107-108 ms with it; perf stat).
      if (surface.triangles.size() < 2048 || threads < 2)
        {
          checks = check_surface(surface, max, false);
          crossing = find_crossing_triangles(surface, max);
          return checks.valid() && crossing.valid() ? recover_boundary(surface, options) : BoundaryRecovery{};
        }
      std::atomic<bool> failed{false};
      std::promise<SurfaceValidation> checked;
      std::shared_future<SurfaceValidation> checks_done = checked.get_future().share();
      auto crossings_done = std::async(std::launch::async, [&surface, &failed, &checked, max] {
        try
          {
            SurfaceValidation v = check_surface(surface, max, false);
            failed = !v.valid();
            checked.set_value(std::move(v));
          }
        catch (...)
          {
            checked.set_exception(std::current_exception()); // else the recovery would wait forever
            throw;
          }
        SurfaceValidation v = find_crossing_triangles(surface, max);
        if (!v.valid())
          failed = true;
        return v;
      });
      options.after_delaunay = [&checks_done, &failed] {
        if (!checks_done.get().valid() || failed)
          throw Stopped{};
      };
      const auto shown = options.progress;
      options.progress = [&failed, shown](const std::string &phase, std::size_t done, std::size_t total) {
        if (failed)
          throw Stopped{};
        if (shown)
          shown(phase, done, total);
      };
      BoundaryRecovery result;
      try
        {
          result = recover_boundary(surface, options);
        }
      catch (const Stopped &)
        {
          result = {};
        }
      catch (...)
        {
          checks = checks_done.get();
          crossing = crossings_done.get();
          throw;
        }
      checks = checks_done.get();
      crossing = crossings_done.get();
      if (!checks.valid() || !crossing.valid())
        result = {};
      return result;
    }

    /// An input problem from an exception of the Delaunay or the recovery.
    SurfaceProblem
    problem_of(const Error &e)
    {
      if (const auto *m = dynamic_cast<const RegionMarkerError *>(&e))
        return {SurfaceProblem::Kind::marker, e.what(), {}, {}, {m->point}};
      if (const auto *m = dynamic_cast<const HoleMarkerError *>(&e))
        return {SurfaceProblem::Kind::marker, e.what(), {}, {}, {m->point}};
      if (const auto *p = dynamic_cast<const InvalidPointError *>(&e))
        return {SurfaceProblem::Kind::non_finite_vertex, e.what(), {}, {VertexId(p->index)}, {p->point}};
      return {SurfaceProblem::Kind::degenerate_input, e.what()};
    }

    /// Refines r.mesh in place, or records why it failed.
    void
    refine(MeshResult &r, const MeshOptions &options)
    {
      MeshRefinementOptions refinement = options.refinement;
      if (options.progress)
        refinement.refinement.progress = [&options](std::size_t inserted, std::size_t waiting) {
          options.progress("refinement", double(inserted) / double(inserted + waiting + 1));
        };
      try
        {
          r.report.refinement = refine_mesh(r.surface, r.mesh, refinement);
        }
      catch (const Error &e)
        {
          r.status = MeshStatus::recovery_failed;
          r.problems.push_back({SurfaceProblem::Kind::refinement_failure, std::string("refinement failed: ") + e.what()});
          ++r.n_problems;
          r.mesh = {};
          return;
        }
      r.report.refined = true;
      RecoveryReport &t = r.report.recovery;
      const MeshRefinementReport &m = r.report.refinement;
      const OptimizationReport &o = m.optimization;
      t.seconds["refinement"] = m.seconds_refinement;
      t.seconds["optimization"] = m.seconds_optimization;
      // Its steps, summed over the rounds (part of "optimization").
      t.seconds["optimization: flips"] = o.seconds_flips;
      t.seconds["optimization: insertion"] = o.seconds_insertion;
      t.seconds["optimization: smoothing"] = o.seconds_smoothing;
      t.seconds["optimization: collapse"] = o.seconds_collapse;
      t.seconds["optimization: worst tets"] = o.seconds_worst;
      t.seconds["optimization: polish"] = o.seconds_polish;
      t.tets = r.mesh.tets.size();
      t.points = r.mesh.points.size();
      t.interior_points = t.points - r.surface.points.size();
      const double bound = refinement.refinement.sliver_bound;
      for (const auto &k : r.mesh.tets)
        r.report.tets_below_dihedral_target +=
          bound > 0 && min_dihedral_angle(r.mesh.points[k[0]], r.mesh.points[k[1]], r.mesh.points[k[2]],
                                          r.mesh.points[k[3]]) < bound;
    }

    /**
     * Whether the refinement's size asks for more points than
     * MeshOptions::max_points; if so r becomes an invalid_input result
     * that says how many and how much memory (about 0.5 kB per point, what
     * the refinement and its queues take per point).
     */
    bool
    too_many_points(MeshResult &r, const MeshOptions &options)
    {
      const double h = options.refinement.refinement.size;
      if (!(h > 0) || options.max_points == 0)
        return false;
      double volume = 0;
      for (const auto &k : r.mesh.tets)
        volume += signed_volume(r.mesh.points[k[0]], r.mesh.points[k[1]], r.mesh.points[k[2]], r.mesh.points[k[3]]);
      const double estimate = 1.5 * volume / (h * h * h);
      if (!(estimate > double(options.max_points)))
        return false;
      char text[256];
      std::snprintf(text, sizeof text,
                    "the refinement's size %g asks for about %.3g points (%.3g GB of memory), more than the %zu "
                    "allowed: choose a larger size, or raise the limit (--max-points)",
                    h, estimate, estimate * 512 / 1e9, options.max_points);
      r.status = MeshStatus::invalid_input;
      r.mesh = {};
      r.problems.push_back({SurfaceProblem::Kind::refinement_failure, text});
      ++r.n_problems;
      return true;
    }

    /**
     * Drops the vertices on no triangle that lie outside the surface (a
     * stray vertex of a CAD export), with a warning each; those inside
     * stay, to be meshed as interior points.  Inside or outside is the
     * parity of a ray's crossings with every triangle, decided exactly
     * (mesh/ray_parity.h); a vertex every ray of four grazes stays.  The
     * test costs a pass over the triangles per unused vertex, so an input
     * with more than 5e7 such pairs keeps them all.
     */
    void
    drop_unused_outside(MeshResult &r, const std::size_t max)
    {
      SurfaceMesh &s = r.surface;
      std::vector<char> used(s.points.size(), 0);
      for (const auto &t : s.triangles)
        used[t[0]] = used[t[1]] = used[t[2]] = 1;
      const std::size_t n_unused = std::count(used.begin(), used.end(), 0);
      if (n_unused == 0 || s.triangles.empty() || double(n_unused) * double(s.triangles.size()) > 5e7)
        return;
      const auto [lo, hi] = bounding_box(s.points);
      const double reach = 4 * (hi[0] - lo[0] + hi[1] - lo[1] + hi[2] - lo[2]);
      const Point3 directions[4] = {{0.8017, 0.4629, 0.3781}, {-0.2673, 0.8018, -0.5345},
                                    {0.5774, -0.5774, 0.5774}, {-0.7071, -0.1, 0.7}};
      std::vector<VertexId> to(s.points.size(), invalid_vertex);
      std::vector<Point3> kept;
      for (VertexId v = 0; v < s.points.size(); ++v)
        {
          bool outside = false;
          if (!used[v])
            for (const Point3 &d : directions)
              {
                const Point3 &p = s.points[v];
                const RayParity parity =
                  crossing_parity(s, {}, p, {p[0] + reach * d[0], p[1] + reach * d[1], p[2] + reach * d[2]});
                if (parity == RayParity::degenerate)
                  continue;
                outside = parity == RayParity::even;
                break;
              }
          if (outside)
            {
              if (r.warnings.size() < max)
                r.warnings.push_back({SurfaceProblem::Kind::unused_vertex,
                                      "vertex " + std::to_string(v) + " at " + to_string(s.points[v]) +
                                        " is on no triangle and outside the surface: dropped",
                                      {},
                                      {v},
                                      {s.points[v]}});
              ++r.n_warnings;
              continue;
            }
          to[v] = static_cast<VertexId>(kept.size());
          kept.push_back(s.points[v]);
        }
      for (auto &t : s.triangles)
        for (VertexId &x : t)
          x = to[x];
      s.points.swap(kept);
    }
  } // namespace

  const char *
  version()
  {
    return INTACT_VERSION;
  }

  const char *
  to_string(const MeshStatus status)
  {
    switch (status)
      {
        case MeshStatus::success:
          return "success";
        case MeshStatus::invalid_input:
          return "invalid_input";
        case MeshStatus::recovery_failed:
          return "recovery_failed";
      }
    return "unknown";
  }

  MeshResult
  mesh_surface(const SurfaceMesh &input, const MeshOptions &options)
  {
    const Clock::time_point start = Clock::now();
    MeshResult r;
    r.surface = input;
    r.report.options_json = internal::options_json(options);
    RecoveryOptions recovery = options.recovery;
    recovery.holes.insert(recovery.holes.end(), input.holes.begin(), input.holes.end());
    recovery.regions.insert(recovery.regions.begin(), input.regions.begin(), input.regions.end());
    recovery.threads = std::max(1u, options.threads);
    if (options.progress)
      recovery.progress = [&options](const std::string &phase, std::size_t done, std::size_t total) {
        options.progress(phase, total > 0 ? double(done) / double(total) : 0.0);
      };

    SurfaceValidation prepared = prepare_surface(r.surface, options.max_reported);
    const double validating = seconds_since(start);
    take_problems(r, prepared, options.max_reported);
    if (!prepared.valid())
      return r;
    drop_unused_outside(r, options.max_reported);
    SurfaceValidation checks, crossing;
    BoundaryRecovery recovered;
    try
      {
        recovered = recover_while_checking(r.surface, recovery, recovery.threads, options.max_reported, checks,
                                           crossing);
      }
    catch (const Error &e)
      {
        take_problems(r, checks, options.max_reported);
        take_problems(r, crossing, options.max_reported);
        if (r.n_problems == 0) // the checks explain it better where they fail
          r.problems.push_back(problem_of(e)), ++r.n_problems;
        return r;
      }
    take_problems(r, checks, options.max_reported);
    take_problems(r, crossing, options.max_reported);
    if (r.n_problems > 0)
      return r;
    r.report.recovery = std::move(recovered.report);
    r.report.recovery.seconds["input validation"] = validating;
    if (!r.report.recovery.success)
      {
        r.status = MeshStatus::recovery_failed;
        for (const std::string &f : r.report.recovery.failures)
          if (r.problems.size() < options.max_reported)
            r.problems.push_back({SurfaceProblem::Kind::recovery_failure, f});
        r.n_problems += r.report.recovery.failures.size();
        return r;
      }
    r.status = MeshStatus::success;
    r.mesh = std::move(recovered.mesh);
    if (options.refine && too_many_points(r, options))
      return r;
    if (options.refine)
      refine(r, options);
    if (r.status == MeshStatus::success && options.measure_quality)
      {
        r.report.quality = measure_quality(r.mesh.points, r.mesh.tets);
        r.report.quality_measured = true;
      }
    r.report.recovery.seconds["total"] = seconds_since(start);
    return r;
  }
} // namespace intact
