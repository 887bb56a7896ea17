#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/name_regions.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_edge_by_volume_point.h>
#include <intact/recovery/recover_edge_in_plane.h>
#include <intact/recovery/recover_face_by_flips.h>
#include <intact/recovery/equal_weight_point.h>
#include <intact/recovery/facet_pieces.h>
#include <intact/recovery/recover_facet.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/coplanar_patches.h>
#include <intact/recovery/recover_patch_by_cavity.h>
#include <intact/recovery/recover_segment.h>
#include <intact/recovery/relocate_suppressed.h>
#include <intact/relocation/star.h>
#include <intact/recovery/remove_exterior.h>
#include <intact/recovery/remove_segment_point.h>
#include <intact/recovery/suppress_steiner_point.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <sstream>

namespace intact
{
  namespace
  {
    using Clock = std::chrono::steady_clock;

    /**
     * The mesh a retry of the suppression starts from (suppress_with_retries()).
     * The mesh's journal records it while that is cheaper than a copy: an
     * attempt changes the tets around a few Steiner points, and on
     * hammer.obj the copy cost more than the suppression.  Where an
     * attempt changes much of the mesh (cheese.off: the journal reached
     * 250 MB), the journal is traded for a copy once it would outgrow one.
     */
    class RetryPoint
    {
    public:
      /// Registers itself in @p slot for its lifetime, so that the
      /// suppression can bound() it between Steiner points.
      RetryPoint(TetMesh &mesh, RetryPoint *&slot)
        : mesh(mesh)
        , slot(slot)
      {
        mesh.begin_journal();
        slot = this;
      }

      ~RetryPoint()
      {
        slot = nullptr;
        if (!copy)
          mesh.end_journal(); // on every way out, exceptions included
      }

      /// Between two Steiner points (no inner journal open): a journal
      /// bigger than a copy of the mesh becomes one.  A saved tet takes
      /// 64 bytes, a tet slot 34.
      void
      bound()
      {
        if (copy || mesh.journal_depth() != 1 || 2 * mesh.journal_entries() <= mesh.n_tet_slots())
          return;
        copy = std::make_unique<TetMesh>(mesh);
        copy->rollback();
        copy->release_journal_memory();
        mesh.end_journal();
        mesh.release_journal_memory();
      }

      /// The mesh as it was when the first attempt began; true if it came
      /// from the copy, false if from the journal.
      bool
      restart()
      {
        if (copy)
          {
            mesh = *copy; // kept for the next retry
            return true;
          }
        mesh.rollback();
        mesh.begin_journal();
        return false;
      }

    private:
      TetMesh &mesh;
      RetryPoint *&slot;
      std::unique_ptr<TetMesh> copy;
    };

    struct Run
    {
      const SurfaceMesh &surface;
      const RecoveryOptions &options;
      RecoveryReport &report;
      TetMesh mesh;
      BoundaryConstraints bc;
      InsertWorkspace workspace;
      std::vector<int> tet_region;
      std::vector<TetId> scratch;
      /// What flips left missing (Step 3), for Step 4.
      MissingConstraints after_flips;
      /// Whether Step 4 recovers planar patches (RecoveryOptions::planar_patches).
      bool planar_patches = false;
      /// Whether Step 3 removes blocking edges recursively (RecoveryOptions::deep_flips).
      bool deep_flips = false;
      /// The run stops after its flips for the planar route (planar_route_at):
      /// decided after the flips, done before the Steiner points.
      bool skip_to_planar = false;
      /// Triangles missing after flips that lie in a planar region: a run
      /// without patches that fails is worth repeating with them only then.
      std::size_t planar_missing = 0;
      /// Of the edges missing after the flips (before volume points), those inside planes.
      std::size_t planar_edges_missing_after_flips = 0;
      /// The interior points recover_edge_by_volume_point() left.
      std::vector<VertexId> volume_point_ids{};
      /// Where a retry of the suppression starts from, while one is possible.
      RetryPoint *retry_point = nullptr;
      /// The suppression order of this attempt.
      SteinerOrder order = SteinerOrder::paper;
      std::uint32_t seed = 1;
      Clock::time_point phase_start = Clock::now();
      /// The Delaunay of the points, kept from the first run for those after it (delaunay_and_flips()).
      std::optional<TetMesh> *delaunay = nullptr;

      void
      phase_done(const std::string &name)
      {
        const auto now = Clock::now();
        report.seconds[name] += std::chrono::duration<double>(now - phase_start).count();
        phase_start = now;
      }
      void
      progress(const std::string &phase, std::size_t done, std::size_t total) const
      {
        if (options.progress)
          options.progress(phase, done, total);
      }
    };

    void
    check_input(const SurfaceMesh &surface)
    {
      for (std::size_t k = 0; k < surface.triangles.size(); ++k)
        {
          const auto &t = surface.triangles[k];
          for (const VertexId v : t)
            if (v >= surface.points.size())
              throw Error("triangle " + std::to_string(k) + " names vertex " + std::to_string(v) + " of " +
                          std::to_string(surface.points.size()));
          if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
              collinear(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]))
            throw Error("triangle " + std::to_string(k) + " (" + std::to_string(t[0]) + " " + std::to_string(t[1]) +
                        " " + std::to_string(t[2]) + ") is degenerate: its corners are collinear");
        }
      if (surface.triangles.empty())
        throw Error("the surface has no triangles");
    }

    /**
     * The input points and the 8 corners of their bounding box grown by
     * half its diagonal.  With the corners, no input face lies on the
     * convex hull: a CAD model's flat sides are then interior planes where
     * the 4-4 flip and edge removal work, instead of hull faces beside
     * ghost tets that no flip may touch.  The corners lie in the exterior
     * and leave with it (Step 9).
     */
    std::vector<Point3>
    points_in_a_box(const std::vector<Point3> &points)
    {
      Point3 lo = points.front(), hi = lo;
      for (const Point3 &p : points)
        for (unsigned int d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
      const double margin =
        0.5 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                        (hi[2] - lo[2]) * (hi[2] - lo[2]));
      std::vector<Point3> all = points;
      for (unsigned int c = 0; c < 8; ++c)
        all.push_back({c & 1 ? hi[0] + margin : lo[0] - margin, c & 2 ? hi[1] + margin : lo[1] - margin,
                       c & 4 ? hi[2] + margin : lo[2] - margin});
      return all;
    }

    /// Is input edge @p e inside a plane: are its two triangles coplanar?
    bool
    is_planar_edge(const Run &run, const std::uint32_t e)
    {
      const auto facets = run.bc.facets_of_edge(e);
      if (facets.size() != 2)
        return false;
      const auto &p = run.surface.points;
      const auto &t = run.surface.triangles[facets[0]], &u = run.surface.triangles[facets[1]];
      const VertexId apex = u[0] + u[1] + u[2] - run.bc.edges[e][0] - run.bc.edges[e][1];
      return orient3d(p[t[0]], p[t[1]], p[t[2]], p[apex]) == 0;
    }

    /// Step 3, beyond the paper: one interior point near each edge the
    /// flips left missing (recover_edge_by_volume_point()).
    void
    recover_by_volume_points(Run &run, const MissingConstraints &m0)
    {
      std::vector<std::array<Point3, 3>> forbidden;
      for (const std::size_t k : m0.missing_triangles)
        {
          const auto &t = run.surface.triangles[k];
          forbidden.push_back({run.surface.points[t[0]], run.surface.points[t[1]], run.surface.points[t[2]]});
        }
      VolumePointLimits limits;
      limits.flip_eligibility = run.options.flip_eligibility;
      for (const auto &e : m0.missing_edges)
        if (find_edge_tet(run.mesh, e[0], e[1], run.scratch) == invalid_tet)
          if (const auto r = recover_edge_by_volume_point(run.mesh, e[0], e[1], forbidden, run.workspace, limits);
              r.recovered)
            run.volume_point_ids.push_back(r.point);
      run.report.volume_points = run.volume_point_ids.size();
    }

    /**
     * Once the boundary is recovered, a volume point whose edge no longer
     * needs it is collapsed onto a neighbour where that does not lower the
     * worst quality of its star (as TetGen removes its volume Steiner
     * points): on a box, two points left where one does (cube.off).
     */
    void
    remove_volume_points(Run &run)
    {
      for (const VertexId v : run.volume_point_ids)
        if (run.mesh.vertex_tet(v) != invalid_tet)
          {
            const double worst = min_quality(star_boundary(run.mesh, v, run.scratch), run.mesh.point(v));
            run.report.volume_points_removed += collapse_point(run.mesh, v, 0, worst).done ? 1 : 0;
          }
    }

    /**
     * The deep flips of Step 2 (remove_edge_recursively()), for the edges
     * the plain flips leave missing: one pass at each depth 1, 2, ...,
     * max_flip_depth, each over the edges the pass before left, as TetGen
     * raises its flip link level only for the segments still missing.  A
     * deeper search costs more per edge, so it is spent only where the
     * shallower one failed (hammer.obj, doc/recovery.md: 171 edges left by
     * the plain flips, 165, 49 and 20 after the passes of depth 1, 2, 3).
     */
    void
    recover_edges_by_deep_flips(Run &run, const MissingConstraints &m0)
    {
      constexpr unsigned int max_flip_depth = 3;
      std::vector<std::array<VertexId, 2>> left;
      for (const auto &e : m0.missing_edges)
        if (find_edge_tet(run.mesh, e[0], e[1], run.scratch) == invalid_tet)
          left.push_back(e);
      for (unsigned int depth = 1; depth <= max_flip_depth && !left.empty(); ++depth)
        {
          std::size_t kept = 0;
          for (const auto &e : left)
            if (recover_edge_by_flips(run.mesh, e[0], e[1], 200, depth, run.options.flip_eligibility).status !=
                EdgeRecovery::Status::recovered)
              left[kept++] = e;
          left.resize(kept);
        }
    }

    /// Is the patch part of a planar region of the surface: more than one
    /// triangle, or one with a coplanar neighbour?  Elsewhere (scans,
    /// organic shapes) recover_facet() does better.
    bool
    in_planar_region(const Run &run, const std::vector<std::size_t> &patch)
    {
      if (patch.size() > 1)
        return true;
      for (const std::uint32_t e : run.bc.facet_edges[patch.front()])
        if (is_planar_edge(run, e))
          return true;
      return false;
    }

    /**
     * The input edges and triangles still missing after the flips and the
     * volume points, marked as find_missing_constraints() marks them.
     * Only what was missing after the Delaunay step can be: everything
     * present then was marked, and no flip or insertion removes a marked
     * edge or face.  So the candidates are @p m0's, in its order, and the
     * pass over every tet is not needed again (doc/recovery.md, session 14).
     */
    MissingConstraints
    still_missing(Run &run, const MissingConstraints &m0)
    {
      MissingConstraints m;
      m.n_edges = m0.n_edges;
      m.n_triangles = m0.n_triangles;
      for (const auto &e : m0.missing_edges)
        if (!mark_edge_constrained(run.mesh, e[0], e[1], run.scratch))
          m.missing_edges.push_back(e);
      for (const std::size_t k : m0.missing_triangles)
        {
          const auto &t = run.surface.triangles[k];
          if (const FaceRef r = find_face(run.mesh, t[0], t[1], t[2], run.scratch); r != invalid_face)
            set_face_constrained(run.mesh, r);
          else
            m.missing_triangles.push_back(k);
        }
      return m;
    }

    /// Planar edges missing after the paper's flips from which the paper's
    /// route is skipped for the planar one (PlanarPatches::when_needed;
    /// 36 until session 12).
    constexpr std::size_t planar_route_at = 9;

    /// Steps 2-3: Delaunay of the points, then flips.
    void
    delaunay_and_flips(Run &run)
    {
      // Every run starts from the same Delaunay of the same points: the
      // runs after the first copy it (on triceratops.off and
      // anchor_dense.off, whose second run takes the planar route, it was
      // 7% of the whole --refine run).
      if (run.delaunay && *run.delaunay)
        run.mesh = **run.delaunay;
      else
        {
          DelaunayOptions dopt;
          dopt.duplicates = DuplicatePolicy::reject;
          dopt.progress = [&](std::size_t d, std::size_t n) { run.progress("delaunay", d, n); };
          run.mesh = std::move(delaunay_tetrahedralize(points_in_a_box(run.surface.points), dopt).mesh);
          if (run.delaunay)
            *run.delaunay = run.mesh;
        }
      run.phase_done("delaunay");
      if (run.options.after_delaunay)
        run.options.after_delaunay();
      run.bc = BoundaryConstraints::from_surface(run.surface);
      const MissingConstraints m0 = find_missing_constraints(run.mesh, run.surface, run.bc.edges, true);
      run.report.missing_edges_after_delaunay = m0.missing_edges.size();
      run.report.missing_faces_after_delaunay = m0.missing_triangles.size();
      // Plane flips belong to the planar route, with the patches: where the
      // paper's route finishes it meshes boxes better (the cube: 45 degrees
      // refined, against 22.4 with one point per side).  With them, an edge
      // inside a plane of the surface is traced in the plane first: the 3D
      // flips would turn the plane's crossing edges into edges that pierce
      // it, which the tracing in the plane cannot handle.
      const bool plane_flips = run.planar_patches && run.options.plane_flips;
      FeasibleRegionSolver solver;
      for (const auto &e : m0.missing_edges)
        {
          // A third point of the plane of a planar edge (an apex of one of
          // its triangles) finds the edges that pierce the plane at e[0].
          const std::uint32_t k = run.bc.edge_index(e[0], e[1]);
          const bool planar = is_planar_edge(run, k);
          const auto &t = run.surface.triangles[run.bc.facets_of_edge(k).front()];
          const Point3 &apex = run.surface.points[t[0] + t[1] + t[2] - e[0] - e[1]];
          const bool in_plane_first = planar && plane_flips;
          const bool eligibility = run.options.flip_eligibility;
          if (!in_plane_first && recover_edge_by_flips(run.mesh, e[0], e[1], 200, 0, eligibility).status ==
                                     EdgeRecovery::Status::recovered)
            continue;
          const EdgeRecovery r = recover_edge_in_plane(run.mesh, e[0], e[1], 256, plane_flips ? &solver : nullptr,
                                                       planar ? &apex : nullptr);
          run.report.plane_flip_points += r.new_points;
          if (in_plane_first && r.status != EdgeRecovery::Status::recovered)
            recover_edge_by_flips(run.mesh, e[0], e[1], 200, 0, eligibility);
        }
      // Deeper flips for what is left: after the first pass, so that edges
      // the plain flips recover take the same flips as without.
      if (run.deep_flips)
        recover_edges_by_deep_flips(run, m0);
      const auto recover_faces = [&] {
        for (const std::size_t k : m0.missing_triangles)
          if (const auto &t = run.surface.triangles[k]; find_face(run.mesh, t[0], t[1], t[2], run.scratch) == invalid_face)
            recover_face_by_flips(run.mesh, t[0], t[1], t[2]);
      };
      recover_faces();
      // The paper's Table 2 counts, before the volume points.
      for (const auto &e : m0.missing_edges)
        if (find_edge_tet(run.mesh, e[0], e[1], run.scratch) == invalid_tet)
          {
            ++run.report.missing_edges_after_flips;
            run.planar_edges_missing_after_flips += is_planar_edge(run, run.bc.edge_index(e[0], e[1])) ? 1 : 0;
          }
      bool planar_missing = false;
      for (const std::size_t k : m0.missing_triangles)
        if (const auto &t = run.surface.triangles[k]; find_face(run.mesh, t[0], t[1], t[2], run.scratch) == invalid_face)
          {
            ++run.report.missing_faces_after_flips;
            planar_missing = planar_missing || in_planar_region(run, {k});
          }
      // A paper's run that will stop for the planar route (Step 4) stops
      // before the volume points: on joint.off they were nearly half of a
      // run whose mesh was then thrown away (doc/recovery.md, session 13).
      run.skip_to_planar = !run.planar_patches && run.options.planar_patches == PlanarPatches::when_needed &&
                           run.planar_edges_missing_after_flips >= planar_route_at && planar_missing;
      if (run.options.volume_points && run.report.missing_edges_after_flips > 0 && !run.skip_to_planar)
        {
          recover_by_volume_points(run, m0);
          recover_faces();
        }
      run.after_flips = still_missing(run, m0);
      run.report.missing_edges_after_volume_points = run.after_flips.missing_edges.size();
      run.report.missing_faces_after_volume_points = run.after_flips.missing_triangles.size();
      run.phase_done("flips");
    }

    /// Step 4 for edges: each of @p missing (input edge indices) made a
    /// chain of constrained subsegments through Steiner points.
    void
    recover_edges(Run &run, const std::vector<std::uint32_t> &missing)
    {
      auto &bc = run.bc;
      for (std::size_t i = 0; i < missing.size(); ++i)
        {
          run.progress("edge recovery", i, missing.size());
          const std::uint32_t e = missing[i];
          const SegmentRecovery r =
            recover_segment(run.mesh, bc.edges[e][0], bc.edges[e][1], run.workspace, run.options.max_steiner_per_edge,
                            run.options.flip_eligibility);
          if (!r.recovered)
            {
              run.report.failures.push_back("input edge " + std::to_string(bc.edges[e][0]) + "-" +
                                            std::to_string(bc.edges[e][1]) + " not recovered: " + r.reason);
              continue;
            }
          bc.set_chain(e, r.chain);
          for (std::size_t j = 0; j + 1 < r.chain.size(); ++j)
            mark_edge_constrained(run.mesh, r.chain[j], r.chain[j + 1], run.scratch);
          for (std::size_t j = 1; j + 1 < r.chain.size(); ++j)
            bc.add_steiner(r.chain[j], SteinerKind::edge, e);
          run.report.max_steiner_per_edge = std::max(run.report.max_steiner_per_edge, r.chain.size() - 2);
        }
    }

    /// One planar patch by its cavity (recover_patch_by_cavity()); false if refused.
    bool
    recover_one_patch(Run &run, const std::vector<std::size_t> &patch, FeasibleRegionSolver &solver,
                      std::vector<VertexId> &disposable)
    {
      PatchInput input;
      const auto &first = run.surface.triangles[patch.front()];
      for (int j = 0; j < 3; ++j)
        input.plane[j] = run.surface.points[first[j]];
      for (const std::size_t k : patch)
        {
          const auto facet = static_cast<std::uint32_t>(k);
          const auto pieces = facet_pieces(run.bc, run.surface, facet, run.mesh.points());
          if (pieces.empty())
            return false;
          input.triangles.insert(input.triangles.end(), pieces.begin(), pieces.end());
          // The chain points: the facet's points but its corners.
          const auto &corners = run.surface.triangles[k];
          for (const VertexId v : run.bc.facet_points(run.surface, facet))
            if (std::find(corners.begin(), corners.end(), v) == corners.end())
              input.in_plane.push_back(v);
        }
      input.disposable = disposable;
      const std::size_t first_new = run.mesh.n_vertices();
      const PatchRecovery r = recover_patch_by_cavity(run.mesh, input, solver);
      if (r.status != PatchRecovery::Status::recovered)
        return false;
      run.report.faces_recovered_by_cavity += patch.size();
      run.report.cavity_points += r.new_points;
      run.report.cavity_points -= r.removed.size();
      for (VertexId v = static_cast<VertexId>(first_new); v < run.mesh.n_vertices(); ++v)
        disposable.push_back(v);
      std::vector<VertexId> kept;
      std::set_difference(disposable.begin(), disposable.end(), r.removed.begin(), r.removed.end(),
                          std::back_inserter(kept));
      disposable = std::move(kept);
      return true;
    }

    /**
     * Step 4 for planar patches (beyond the paper): the missing triangles
     * of one plane, joined across their missing edges, are recovered by
     * re-meshing the tets that cross them (recover_patch_by_cavity()),
     * with no Steiner point in the plane.  Their outlines are chains by
     * now; a triangle whose edges are split is given as the triangulation
     * of its polygon.
     */
    void
    recover_planar_patches(Run &run)
    {
      std::vector<std::size_t> missing;
      for (const std::size_t k : run.after_flips.missing_triangles)
        {
          const auto &t = run.surface.triangles[k];
          if (find_face(run.mesh, t[0], t[1], t[2], run.scratch) == invalid_face)
            missing.push_back(k);
        }
      if (missing.empty())
        return;
      FeasibleRegionSolver solver;
      const auto patches = coplanar_patches(run.mesh, run.surface, missing);
      // The interior points patches add; a later cavity may swallow them.
      std::vector<VertexId> disposable;
      std::vector<std::size_t> waiting;
      for (std::size_t i = 0; i < patches.size(); ++i)
        if (in_planar_region(run, patches[i]))
          waiting.push_back(i);
      // A patch refused now may succeed once a later one is recovered: its
      // faces then bound the cavity (nested solids, whose inner caps stop
      // the outer caps' cavities).  Passes end when one recovers nothing.
      for (std::size_t before = waiting.size() + 1; !waiting.empty() && waiting.size() < before;)
        {
          before = waiting.size();
          std::vector<std::size_t> refused;
          for (const std::size_t i : waiting)
            {
              run.progress("patch recovery", i, patches.size());
              if (!recover_one_patch(run, patches[i], solver, disposable))
                refused.push_back(i);
            }
          waiting = std::move(refused);
        }
    }

    /**
     * Step 4, beyond the paper: the points on split edges go again while
     * only edges are constraints (remove_segment_point()), in passes
     * while any goes.  An edge left whole is then an edge of the mesh,
     * and its triangles may come by flips alone.
     */
    void
    remove_segment_points(Run &run)
    {
      auto &bc = run.bc;
      std::vector<std::array<Point3, 3>> missing;
      for (const std::size_t k : run.after_flips.missing_triangles)
        {
          const auto &t = run.surface.triangles[k];
          missing.push_back({run.surface.points[t[0]], run.surface.points[t[1]], run.surface.points[t[2]]});
        }
      for (bool progress = true; progress;)
        {
          progress = false;
          for (auto it = bc.split_chains.begin(); it != bc.split_chains.end();)
            {
              auto &chain = it->second;
              for (std::size_t j = 1; j + 1 < chain.size();)
                if (VertexId added = invalid_vertex; remove_segment_point(run.mesh, chain[j], chain[j - 1], chain[j + 1],
                                                                          missing, &run.workspace, added))
                  {
                    if (added != invalid_vertex)
                      run.volume_point_ids.push_back(added);
                    bc.steiner[bc.steiner_of_vertex.at(chain[j])].state = SteinerState::interior;
                    ++run.report.segment_points_removed;
                    chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(j));
                    progress = true;
                  }
                else
                  ++j;
              it = chain.size() == 2 ? bc.split_chains.erase(it) : std::next(it);
            }
        }
    }

    /// Step 4: Steiner points on the edges, then on the triangles still missing.
    bool
    insert_steiner_points(Run &run)
    {
      auto &bc = run.bc; // built with the flips (Step 3)
      // Edges inside a plane wait for their patch's cavity.
      std::vector<std::uint32_t> now, later;
      for (const auto &e : run.after_flips.missing_edges)
        {
          const std::uint32_t k = bc.edge_index(e[0], e[1]);
          (run.planar_patches && is_planar_edge(run, k) ? later : now).push_back(k);
        }
      for (const std::size_t k : run.after_flips.missing_triangles)
        run.planar_missing += in_planar_region(run, {k}) ? 1 : 0;
      run.report.planar_edges_missing_after_flips = run.planar_edges_missing_after_flips;
      // Edges missing inside planes: the paper's route puts Steiner points
      // in them, which must then leave a flat neighbourhood, and where it
      // fails it fails slowly.  With the paper's flips alone
      // (--planar-patches never --deep-flips never) the boxes, mpi_triang
      // and part miss 2 and finish, and P 8; rotor 13, handle 26, dragknob
      // 40 and joint 85 fail after 0.35 to 1.2 s.  anchor_dense 18,
      // triceratops 26, pipe 34 and spool 51 finish too, but so does the
      // planar route, and after --refine both beat TetGen's worst angle
      // and mean gamma there (pipe's mean gamma 0.106 -> 0.084, TetGen
      // 0.065; doc/quality.md).  So from 9 straight to the planar route.
      // Below, the paper's route meshes better: the boxes with 6 tets
      // where patches leave interior points, P refined to 11.3 degrees
      // against 6.7.  Still a threshold read off this corpus.
      if (run.skip_to_planar)
        {
          run.report.failures.push_back(std::to_string(run.report.planar_edges_missing_after_flips) +
                                        " edges inside planes are missing after flips: the planar route");
          return false;
        }
      recover_edges(run, now);
      if (!run.report.failures.empty())
        return false;
      if (run.options.segment_point_removal)
        remove_segment_points(run);
      if (run.planar_patches)
        recover_planar_patches(run);
      std::vector<std::uint32_t> left;
      for (const std::uint32_t k : later)
        if (find_edge_tet(run.mesh, bc.edges[k][0], bc.edges[k][1], run.scratch) == invalid_tet)
          left.push_back(k);
        else
          mark_edge_constrained(run.mesh, bc.edges[k][0], bc.edges[k][1], run.scratch);
      recover_edges(run, left);
      run.report.steiner_points_on_edges = bc.steiner.size();
      if (!run.report.failures.empty())
        return false;
      if (run.options.segment_point_removal)
        remove_segment_points(run);
      // The triangles flips recovered are faces, constrained since Step 3.
      {
        std::vector<char> missing_triangle(run.surface.triangles.size(), 0);
        for (const std::size_t k : run.after_flips.missing_triangles)
          missing_triangle[k] = 1;
        for (std::uint32_t k = 0; k < run.surface.triangles.size(); ++k)
          if (!missing_triangle[k])
            {
              const auto &t = run.surface.triangles[k];
              bc.subfaces[make_face_key(t[0], t[1], t[2])] = k;
            }
      }
      for (std::uint32_t k = 0; k < run.surface.triangles.size(); ++k)
        {
          const auto &t = run.surface.triangles[k];
          if (bc.subfaces.count(make_face_key(t[0], t[1], t[2])))
            continue;
          run.progress("facet recovery", k, run.surface.triangles.size());
          if (run.options.segment_point_removal &&
              std::none_of(bc.facet_edges[k].begin(), bc.facet_edges[k].end(),
                           [&](const std::uint32_t e) { return bc.split_chains.count(e) > 0; }) &&
              recover_face_by_flips(run.mesh, t[0], t[1], t[2]).status == FaceRecovery::Status::recovered)
            {
              bc.subfaces[make_face_key(t[0], t[1], t[2])] = k;
              continue;
            }
          const FacetRecovery r = recover_facet(run.mesh, bc, run.surface, k, run.workspace,
                                                run.options.max_steiner_per_facet);
          run.report.max_steiner_per_face = std::max<std::size_t>(run.report.max_steiner_per_face, r.n_steiner);
          if (!r.recovered)
            run.report.failures.push_back("input triangle " + std::to_string(k) + " not recovered: " + r.reason);
        }
      run.report.steiner_points_on_faces = bc.steiner.size() - run.report.steiner_points_on_edges;
      run.phase_done("steiner insertion");
      return run.report.failures.empty();
    }

    /// Suppresses @p order (skipping points no longer on the boundary) and
    /// relocates what it suppressed; repeats for points that could not be
    /// suppressed while that makes progress.
    void
    suppress_and_relocate(Run &run, const std::vector<VertexId> &order, FeasibleRegionSolver &solver)
    {
      std::vector<VertexId> todo = order;
      for (unsigned int pass = 0; pass < 8 && !todo.empty(); ++pass)
        {
          std::vector<VertexId> suppressed, failed;
          for (std::size_t i = 0; i < todo.size(); ++i)
            {
              run.progress("suppression", i, todo.size());
              if (run.mesh.vertex_tet(todo[i]) == invalid_tet ||
                  run.bc.steiner[run.bc.steiner_of_vertex.at(todo[i])].state != SteinerState::on_boundary)
                continue;
              if (run.retry_point)
                run.retry_point->bound();
              const Suppression s = suppress_steiner_point(run.mesh, run.bc, run.surface, todo[i], run.tet_region);
              if (s.done)
                suppressed.insert(suppressed.end(), s.points.begin(), s.points.end());
              else
                failed.push_back(todo[i]);
            }
          const RelocationRounds r = relocate_suppressed(run.mesh, run.bc, suppressed, solver, run.options.relocation, 64,
                                                         run.options.remesh_locked_points);
          if (run.retry_point)
            run.retry_point->bound();
          run.report.suppression_iterations += r.iterations;
          run.report.locked_points += r.locked;
          run.report.relocations_laplacian += r.by_laplacian;
          run.report.relocations_lp += r.by_linear_programming;
          run.report.face_swaps += r.face_swaps;
          run.report.collapsed_points += r.collapsed;
          run.report.remeshed_points += r.remeshed;
          if (failed.size() == todo.size() && r.iterations == 0)
            break;
          todo.swap(failed);
        }
    }

    /// Steps 5-8: edge points in the order of §3.1.2, then facet points by weight (§3.2.2).
    void
    suppress_steiner_points(Run &run)
    {
      FeasibleRegionSolver solver;
      std::mt19937 random(run.seed);
      std::vector<VertexId> order;
      // By edge index, as when every edge had a chain (the unsplit ones
      // gave no point and drew no random number).
      for (const auto &[e, chain] : run.bc.split_chains)
        for (const VertexId v : edge_suppression_order(chain, run.order, random))
          order.push_back(v);
      suppress_and_relocate(run, order, solver);
      run.phase_done("edge suppression");
      for (std::uint32_t k = 0; k < run.bc.facet_steiner.size(); ++k)
        {
          if (run.bc.facet_steiner[k].empty())
            continue;
          // Ascending weight, recomputed as the points leave; ties by id.
          std::vector<VertexId> facet_order;
          if (run.order == SteinerOrder::random)
            {
              facet_order = run.bc.facet_steiner[k];
              std::shuffle(facet_order.begin(), facet_order.end(), random);
            }
          else
            {
              // Cases I and II of §3.2.2: equal weights get the extra point
              // first, and it is suppressed last.
              const VertexId extra = add_equal_weight_point(run.mesh, run.bc, run.tet_region, k, run.scratch);
              std::vector<std::pair<unsigned int, VertexId>> weighted;
              for (const VertexId s : run.bc.facet_steiner[k])
                if (s != extra)
                  weighted.emplace_back(steiner_weight(run.mesh, run.bc, k, s, run.scratch), s);
              std::sort(weighted.begin(), weighted.end());
              for (const auto &w : weighted)
                facet_order.push_back(w.second);
              if (extra != invalid_vertex)
                {
                  facet_order.push_back(extra);
                  ++run.report.equal_weight_points;
                }
            }
          suppress_and_relocate(run, facet_order, solver);
        }
      run.phase_done("facet suppression");
    }

    /// The final checks of the boundary; failures are listed in the report.
    void
    verify(Run &run)
    {
      auto &report = run.report;
      for (const SteinerPoint &s : run.bc.steiner)
        if (s.state != SteinerState::interior && run.mesh.vertex_tet(s.vertex) != invalid_tet)
          {
            ++report.boundary_steiner_points_remaining;
            if (report.failures.size() < 50)
              report.failures.push_back(
                std::string(s.state == SteinerState::on_boundary ? "boundary Steiner point " : "flat tets at Steiner point ") +
                std::to_string(s.vertex) + " at " + to_string(run.mesh.point(s.vertex)) + " on input " +
                (s.kind == SteinerKind::edge ? "edge " + std::to_string(run.bc.edges[s.host][0]) + "-" +
                                                 std::to_string(run.bc.edges[s.host][1])
                                             : "triangle " + std::to_string(s.host)));
          }
      for (std::uint32_t k = 0; k < run.surface.triangles.size(); ++k)
        {
          const auto &t = run.surface.triangles[k];
          if (find_face(run.mesh, t[0], t[1], t[2], run.scratch) == invalid_face && report.failures.size() < 50)
            report.failures.push_back("input triangle " + std::to_string(k) + " is not a face");
        }
      ValidityOptions checks;
      checks.threads = run.options.threads;
      const ValidityReport v = check_validity(run.mesh, checks);
      if (!v.valid())
        report.failures.push_back("the mesh is invalid: " + v.summary());
      report.success = report.failures.empty();
    }

    /**
     * Steps 5-8, and again from the same semi-constrained mesh with seeded
     * random orders if they leave Steiner points: on the corpus the paper's
     * order locks fewer points on average, yet on a few models a random
     * order is the one that finishes (doc/recovery.md).  The report keeps
     * the figures of the last attempt and counts the attempts.  The mesh
     * goes back through a RetryPoint.
     */
    void
    suppress_with_retries(Run &run)
    {
      run.order = run.options.steiner_order;
      run.seed = run.options.random_seed;
      RetryPoint retry_point(run.mesh, run.retry_point);
      const BoundaryConstraints bc = run.bc;
      const std::vector<int> regions = run.tet_region;
      for (unsigned int attempt = 0;; ++attempt)
        {
          auto &r = run.report;
          r.suppression_attempts = attempt + 1;
          r.suppression_iterations = r.locked_points = r.relocations_laplacian = r.relocations_lp = 0;
          r.face_swaps = r.collapsed_points = r.remeshed_points = r.equal_weight_points = 0;
          r.volume_points_removed = 0;
          r.boundary_steiner_points_remaining = 0;
          r.failures.clear();
          suppress_steiner_points(run);
          remove_volume_points(run);
          verify(run);
          run.phase_done("verification");
          // Another order rescues a few stuck points (rotor.off: 2), never
          // hundreds (joint.off, oblong.off): fail fast then.
          constexpr std::size_t max_left_for_retry = 16;
          if (r.success || attempt == run.options.suppression_retries ||
              r.boundary_steiner_points_remaining > max_left_for_retry)
            return;
          ++(retry_point.restart() ? r.retries_from_copy : r.retries_from_journal);
          run.bc = bc;
          run.tet_region = regions;
          run.order = SteinerOrder::random;
          run.seed = run.options.random_seed + attempt + 1;
        }
    }

    /// The domain tets, input points first with their own indices.
    VolumeMesh
    extract(const Run &run)
    {
      VolumeMesh out;
      const TetMesh &mesh = run.mesh;
      std::vector<VertexId> id(mesh.n_vertices(), invalid_vertex);
      const std::size_t n_input = run.surface.points.size();
      out.points.assign(run.surface.points.begin(), run.surface.points.end());
      for (VertexId v = 0; v < n_input; ++v)
        id[v] = v;
      for (VertexId v = static_cast<VertexId>(n_input); v < mesh.n_vertices(); ++v)
        if (mesh.vertex_tet(v) != invalid_tet)
          {
            id[v] = static_cast<VertexId>(out.points.size());
            out.points.push_back(mesh.point(v));
          }
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
          {
            const auto v = mesh.tet(t);
            out.tets.push_back({id[v[0]], id[v[1]], id[v[2]], id[v[3]]});
            out.regions.push_back(run.tet_region[t]);
          }
      return out;
    }
  } // namespace

  namespace
  {
    /// Steps 1-9 on a fresh run; the outcome is in run.report.
    void
    run_pipeline(Run &run)
    {
      const SurfaceMesh &surface = run.surface;
      RecoveryReport &report = run.report;
      delaunay_and_flips(run);
      if (!insert_steiner_points(run))
        return;
      const RegionAssignment regions = remove_exterior(run.mesh, run.bc, surface, run.tet_region, run.options.holes);
      report.regions = regions.n_regions;
      if (!regions.problem.empty())
        report.failures.push_back(regions.problem);
      // Every input vertex is on the boundary, so on a domain tet: if the
      // exterior flood reached one, the recovered boundary leaks.
      for (VertexId v = 0; v < surface.points.size() && report.failures.empty(); ++v)
        if (run.mesh.vertex_tet(v) == invalid_tet)
          report.failures.push_back("the recovered boundary is not closed: input vertex " + std::to_string(v) +
                                    " at " + to_string(surface.points[v]) + " ended in the exterior");
      run.phase_done("exterior removal");
      if (report.failures.empty())
        suppress_with_retries(run);
    }
  } // namespace

  namespace
  {
    /// A route: which of the recovery's switches a run uses.
    struct Route
    {
      bool planar, deep, plane_flips;
    };

    /**
     * The routes in the order tried.  Last, where plane flips are on and
     * planar patches allowed: the planar routes without plane flips.  Caps
     * of many cocircular vertices (a cylinder's 1,000-gon end) defeat the
     * plane flips, whose interior points leave flat tets at the Steiner
     * points of the cap's diagonals, while re-meshing the patch's cavity
     * recovers them (with deep flips: 1.0 s).
     */
    std::vector<Route>
    routes_to_try(const RecoveryOptions &options)
    {
      std::vector<Route> routes;
      for (const bool deep : {false, true})
        {
          if ((deep && options.deep_flips == DeepFlips::never) || (!deep && options.deep_flips == DeepFlips::always))
            continue;
          // With deep flips the planar route first: the paper's route,
          // which would stop at once for the planar one on CAD models
          // (planar_route_at), is then for the rest (boot.obj).
          for (const bool planar : deep ? std::vector<bool>{true, false} : std::vector<bool>{false, true})
            if ((planar || options.planar_patches != PlanarPatches::always) &&
                (!planar || options.planar_patches != PlanarPatches::never))
              routes.push_back({planar, deep, options.plane_flips});
        }
      if (options.plane_flips && options.planar_patches != PlanarPatches::never)
        for (const bool deep : {false, true})
          if ((!deep || options.deep_flips != DeepFlips::never) && (deep || options.deep_flips != DeepFlips::always))
            routes.push_back({true, deep, false});
      return routes;
    }
  } // namespace

  BoundaryRecovery
  recover_boundary(const SurfaceMesh &surface, const RecoveryOptions &options)
  {
    check_input(surface);
    BoundaryRecovery result;
    RecoveryReport &report = result.report;
    report.input_vertices = surface.points.size();
    report.input_triangles = surface.triangles.size();
    const auto start = Clock::now();
    // Each route runs from scratch only if those before failed; the phase
    // times add up.
    const std::vector<Route> routes = routes_to_try(options);
    RecoveryOptions without_plane_flips = options;
    without_plane_flips.plane_flips = false;
    std::unique_ptr<Run> run;
    std::optional<TetMesh> delaunay;
    // A planar route only helps if some missing triangle lies in a plane:
    // when_needed skips it if the first run, the paper's, found none.
    bool planar_useful = true;
    // The failure to report: that of the last run that did not merely
    // stop for the planar route (whose run came before, with deep flips).
    RecoveryReport failed;
    // Another run's report in place of this one, with the phase times and
    // the count of runs kept.
    auto replace_report = [&report](RecoveryReport next) {
      next.seconds = std::move(report.seconds);
      next.runs = report.runs;
      report = std::move(next);
    };
    for (const auto &[planar, deep, plane_flips] : routes)
      {
        if (planar && !planar_useful)
          continue;
        if (run)
          {
            if (!run->skip_to_planar || failed.failures.empty())
              failed = report;
            RecoveryReport fresh;
            fresh.input_vertices = surface.points.size();
            fresh.input_triangles = surface.triangles.size();
            replace_report(std::move(fresh));
          }
        run = std::make_unique<Run>(
          Run{surface, plane_flips ? options : without_plane_flips, report, {}, {}, {}, {}, {}, {}});
        run->delaunay = &delaunay;
        run->planar_patches = planar;
        run->deep_flips = deep;
        report.planar_patches = planar ? 1 : 0;
        report.deep_flips = deep ? 1 : 0;
        ++report.runs;
        run_pipeline(*run);
        if (report.success)
          break;
        if (report.runs == 1 && !planar && options.planar_patches == PlanarPatches::when_needed)
          planar_useful = run->planar_missing > 0;
      }
    if (!report.success && run->skip_to_planar && !failed.failures.empty())
      replace_report(std::move(failed));
    if (report.success)
      {
        number_regions(run->mesh, run->bc, surface, run->tet_region);
        result.mesh = extract(*run);
        name_regions(result.mesh, surface, options.regions);
        run->phase_done("regions and extraction");
      }
    report.seconds["total"] = std::chrono::duration<double>(Clock::now() - start).count();
    if (!report.success)
      return result;
    report.tets = result.mesh.tets.size();
    report.points = result.mesh.points.size();
    report.interior_points = report.points - surface.points.size();
    return result;
  }

  std::string
  RecoveryReport::to_json() const
  {
    std::ostringstream o;
    o.precision(6);
    o << "{\n  \"success\": " << (success ? "true" : "false");
    const std::pair<const char *, std::size_t> counts[] = {
      {"input_vertices", input_vertices},
      {"input_triangles", input_triangles},
      {"missing_edges_after_delaunay", missing_edges_after_delaunay},
      {"missing_faces_after_delaunay", missing_faces_after_delaunay},
      {"missing_edges_after_flips", missing_edges_after_flips},
      {"missing_faces_after_flips", missing_faces_after_flips},
      {"missing_edges_after_volume_points", missing_edges_after_volume_points},
      {"missing_faces_after_volume_points", missing_faces_after_volume_points},
      {"steiner_points_on_edges", steiner_points_on_edges},
      {"steiner_points_on_faces", steiner_points_on_faces},
      {"max_steiner_per_edge", max_steiner_per_edge},
      {"max_steiner_per_face", max_steiner_per_face},
      {"suppression_iterations", suppression_iterations},
      {"locked_points", locked_points},
      {"relocations_laplacian", relocations_laplacian},
      {"relocations_lp", relocations_lp},
      {"face_swaps", face_swaps},
      {"collapsed_points", collapsed_points},
      {"remeshed_points", remeshed_points},
      {"equal_weight_points", equal_weight_points},
      {"faces_recovered_by_cavity", faces_recovered_by_cavity},
      {"cavity_points", cavity_points},
      {"planar_patches", planar_patches},
      {"deep_flips", deep_flips},
      {"volume_points", volume_points},
      {"volume_points_removed", volume_points_removed},
      {"segment_points_removed", segment_points_removed},
      {"runs", runs},
      {"suppression_attempts", suppression_attempts},
      {"retries_from_journal", retries_from_journal},
      {"retries_from_copy", retries_from_copy},
      {"boundary_steiner_points_remaining", boundary_steiner_points_remaining},
      {"interior_points", interior_points},
      {"plane_flip_points", plane_flip_points},
      {"planar_edges_missing_after_flips", planar_edges_missing_after_flips},
      {"tets", tets},
      {"points", points},
      {"regions", regions}};
    for (const auto &[key, value] : counts)
      o << ",\n  \"" << key << "\": " << value;
    o << ",\n  \"seconds\": {";
    bool first = true;
    for (const auto &[phase, s] : seconds)
      {
        o << (first ? "" : ", ") << "\"" << phase << "\": " << s;
        first = false;
      }
    o << "},\n  \"failures\": [";
    for (std::size_t i = 0; i < failures.size(); ++i)
      {
        o << (i ? ",\n    \"" : "\n    \"");
        for (const char c : failures[i])
          if (c == '"' || c == '\\')
            o << '\\' << c;
          else if (c == '\n')
            o << "\\n";
          else if (static_cast<unsigned char>(c) < 0x20)
            o << ' ';
          else
            o << c;
        o << '"';
      }
    o << (failures.empty() ? "]" : "\n  ]") << "\n}\n";
    return o.str();
  }
} // namespace intact
