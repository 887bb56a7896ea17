#include "remesh_state.h"

#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace intact
{
  struct MovingMesh::State : remesh::RemeshState
  {};

  MovingMesh::MovingMesh(const VolumeMesh &mesh, const SurfaceMesh &surface)
    : state_(std::make_unique<State>())
  {
    State &s = *state_;
    if (mesh.points.size() < surface.points.size() || mesh.regions.size() != mesh.tets.size())
      throw Error("MovingMesh: the mesh must have the surface's points first and one region per tet");
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      if (mesh.points[i] != surface.points[i])
        throw Error("MovingMesh: mesh point " + std::to_string(i) + " is not surface point " + std::to_string(i));
    s.surface = surface;
    s.n_surface = surface.points.size();
    s.points = mesh.points;
    s.vertex_tets.resize(mesh.points.size());
    std::unordered_map<FaceKey, int, FaceKeyHash> faces;
    for (const auto &t : surface.triangles)
      faces[make_face_key(t[0], t[1], t[2])] = 0;
    for (std::size_t i = 0; i < mesh.tets.size(); ++i)
      {
        const auto &t = mesh.tets[i];
        for (const VertexId v : t)
          if (v >= mesh.points.size())
            throw Error("MovingMesh: tet " + std::to_string(i) + " names vertex " + std::to_string(v));
        if (orient3d(s.points[t[0]], s.points[t[1]], s.points[t[2]], s.points[t[3]]) <= 0)
          throw Error("MovingMesh: tet " + std::to_string(i) + " is not strictly positive");
        s.add_tet(t, mesh.regions[i]);
        for (unsigned int f = 0; f < 4; ++f)
          if (auto it = faces.find(make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4])); it != faces.end())
            ++it->second;
      }
    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        if (faces[make_face_key(t[0], t[1], t[2])] == 0)
          throw Error("MovingMesh: surface triangle " + std::to_string(k) + " is not a face of the mesh");
        s.constrained.insert(make_face_key(t[0], t[1], t[2]));
      }
    for (VertexId v = static_cast<VertexId>(mesh.points.size()); v-- > s.n_surface;)
      if (s.vertex_tets[v].empty())
        s.free_vertices.push_back(v);
  }

  MovingMesh::~MovingMesh() = default;
  MovingMesh::MovingMesh(MovingMesh &&) noexcept = default;
  MovingMesh &
  MovingMesh::operator=(MovingMesh &&) noexcept = default;

  const SurfaceMesh &
  MovingMesh::surface() const
  {
    return state_->surface;
  }

  std::size_t
  MovingMesh::n_tets() const
  {
    return state_->n_live;
  }

  VolumeMesh
  MovingMesh::volume() const
  {
    const State &s = *state_;
    VolumeMesh out;
    std::vector<VertexId> id(s.points.size(), invalid_vertex);
    for (VertexId v = 0; v < s.points.size(); ++v)
      if (v < s.n_surface || !s.vertex_tets[v].empty())
        {
          id[v] = static_cast<VertexId>(out.points.size());
          out.points.push_back(s.points[v]);
        }
    for (TetId t = 0; t < s.tets.size(); ++t)
      if (s.alive[t])
        {
          const auto &v = s.tets[t];
          out.tets.push_back({id[v[0]], id[v[1]], id[v[2]], id[v[3]]});
          out.regions.push_back(s.regions[t]);
        }
    return out;
  }

  namespace
  {
    /// The live ones of @p tets, sorted, each once (slots are reused).
    std::vector<TetId>
    live(const remesh::RemeshState &s, std::vector<TetId> tets)
    {
      std::sort(tets.begin(), tets.end());
      tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
      tets.erase(std::remove_if(tets.begin(), tets.end(), [&](const TetId t) { return !s.alive[t]; }), tets.end());
      return tets;
    }

    double
    worst_dihedral(const remesh::RemeshState &s, const std::vector<TetId> &tets)
    {
      double worst = 180;
      for (const TetId t : tets)
        if (s.alive[t])
          {
            const auto &v = s.tets[t];
            worst = std::min(worst, min_dihedral_angle(s.points[v[0]], s.points[v[1]], s.points[v[2]], s.points[v[3]]));
          }
      return worst;
    }

    /// A few rounds of optimize_region(): each works on what the previous
    /// one left below the threshold among @p touched (which gains the new
    /// tets), and stops when it cannot raise the worst angle.
    void
    optimize_touched(remesh::RemeshState &s, std::vector<TetId> &touched, const RemeshOptions &options,
                     RemeshReport &report)
    {
      for (unsigned int round = 0; round < 3; ++round)
        {
          std::vector<TetId> bad = remesh::bad_tets(s, live(s, touched), options.dihedral_threshold);
          if (bad.empty())
            break;
          const std::vector<TetId> improved = remesh::optimize_region(s, std::move(bad), options);
          if (improved.empty())
            break;
          ++report.optimized_regions;
          touched.insert(touched.end(), improved.begin(), improved.end());
        }
    }

    /// Remeshes every part of @p cavity, growing the parts that fail;
    /// returns the parts and their meshes, or an empty list and a reason.
    std::vector<std::pair<std::vector<TetId>, remesh::CavityMesh>>
    remesh_parts(const remesh::RemeshState &s, std::vector<TetId> &cavity, const RemeshOptions &options,
                 RemeshReport &report)
    {
      std::map<std::vector<TetId>, remesh::CavityMesh> done;
      unsigned int layers = 0; // growths by a layer, beside those by crossed tets
      for (unsigned int growth = 0;; ++growth)
        {
          std::vector<std::pair<std::vector<TetId>, remesh::CavityMesh>> parts;
          std::vector<TetId> grow, extra;
          std::string failure;
          if (!remesh::close_cavity(s, cavity, 32))
            {
              report.reason = "the cavity's boundary stays pinched (not a manifold) after 32 rounds of growth";
              return {};
            }
          for (auto &part : remesh::cavity_components(s, cavity))
            {
              auto it = done.find(part);
              if (it == done.end())
                it = done.emplace(part, remesh::remesh_cavity(s, part, options)).first;
              const remesh::CavityMesh &m = it->second;
              // A part that the moved surface crosses takes in the tets it
              // crosses; a part that fails otherwise grows by a layer.
              if (!m.ok)
                {
                  failure = m.failure + " (cavity of " + std::to_string(part.size()) + " tets)";
                  if (!m.grow.empty())
                    extra.insert(extra.end(), m.grow.begin(), m.grow.end());
                  else
                    grow.insert(grow.end(), part.begin(), part.end());
                }
              parts.emplace_back(std::move(part), m);
            }
          if (grow.empty() && extra.empty())
            return parts;
          if (layers == options.max_growth || growth == options.max_growth + 16)
            {
              report.reason = failure;
              return {};
            }
          ++report.growth_steps;
          if (!grow.empty())
            {
              ++layers;
              remesh::grow_cavity(s, grow, 1);
            }
          cavity.insert(cavity.end(), grow.begin(), grow.end());
          cavity.insert(cavity.end(), extra.begin(), extra.end());
          std::sort(cavity.begin(), cavity.end());
          cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
        }
    }
  } // namespace

  RemeshReport
  MovingMesh::move(const std::vector<VertexId> &vertices, const std::vector<Point3> &positions,
                   const RemeshOptions &options)
  {
    RemeshReport report = move_once(vertices, positions, options);
    if (report.status != RemeshStatus::failed || options.max_substeps < 2)
      return report;
    // A move too large to remesh in one go is made in two halves (the
    // positions interpolated linearly), each of which may halve again.
    // If the halves fail too, the mesh must be as before: keep a copy.
    // O(mesh), but only on this rare path.
    const State before = *state_;
    const State &s = *state_;
    std::vector<Point3> middle(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
      for (int d = 0; d < 3; ++d)
        middle[i][d] = 0.5 * (s.points[vertices[i]][d] + positions[i][d]);
    RemeshOptions half = options;
    half.max_substeps = options.max_substeps / 2;
    RemeshReport first = move(vertices, middle, half);
    RemeshReport second;
    if (first.status != RemeshStatus::failed)
      second = move(vertices, positions, half);
    if (first.status == RemeshStatus::failed || second.status == RemeshStatus::failed)
      {
        *state_ = before;
        report.reason += "; in halves too: " + (first.status == RemeshStatus::failed ? first.reason : second.reason);
        return report;
      }
    second.substeps = first.substeps + second.substeps;
    second.moved_vertices = report.moved_vertices;
    for (const RemeshReport *r : {&first, &report})
      {
        second.relaxed_vertices += r->relaxed_vertices;
        second.bad_tets += r->bad_tets;
        second.cavities += r->cavities;
        second.cavity_tets += r->cavity_tets;
        second.new_tets += r->new_tets;
        second.new_points += r->new_points;
        second.inner_constraints += r->inner_constraints;
        second.growth_steps += r->growth_steps;
        second.optimized_regions += r->optimized_regions;
        second.seconds += r->seconds;
      }
    second.worst_dihedral = std::min(first.worst_dihedral, second.worst_dihedral);
    return second;
  }

  RemeshReport
  MovingMesh::move_once(const std::vector<VertexId> &vertices, const std::vector<Point3> &positions,
                        const RemeshOptions &options)
  {
    const auto start = std::chrono::steady_clock::now();
    State &s = *state_;
    if (vertices.size() != positions.size())
      throw Error("MovingMesh::move: " + std::to_string(vertices.size()) + " vertices but " +
                  std::to_string(positions.size()) + " positions");
    for (std::size_t i = 0; i < vertices.size(); ++i)
      {
        if (vertices[i] >= s.n_surface)
          throw Error("MovingMesh::move: vertex " + std::to_string(vertices[i]) + " is not a surface vertex");
        for (const double x : positions[i])
          if (!std::isfinite(x))
            throw InvalidPointError(i, positions[i]);
      }
    RemeshReport report;
    report.moved_vertices = vertices.size();
    // Positions before the step, to undo it.
    std::vector<std::pair<VertexId, Point3>> undo;
    std::vector<Point3> displacement;
    for (std::size_t i = 0; i < vertices.size(); ++i)
      {
        const VertexId v = vertices[i];
        undo.emplace_back(v, s.points[v]);
        displacement.push_back(
          {positions[i][0] - s.points[v][0], positions[i][1] - s.points[v][1], positions[i][2] - s.points[v][2]});
        s.points[v] = positions[i];
      }
    std::vector<VertexId> band;
    for (const auto &[v, u] : remesh::relax_vertices(s, vertices, displacement, options))
      {
        undo.emplace_back(v, s.points[v]);
        band.push_back(v);
        for (int k = 0; k < 3; ++k)
          s.points[v][k] += u[k];
      }
    report.relaxed_vertices = band.size();
    std::vector<VertexId> touched = vertices;
    touched.insert(touched.end(), band.begin(), band.end());
    std::vector<TetId> moved_tets = remesh::tets_of(s, touched);
    // The tets an earlier step left below the threshold are looked at again.
    moved_tets.insert(moved_tets.end(), s.pending_bad.begin(), s.pending_bad.end());
    moved_tets = live(s, moved_tets);
    std::vector<TetId> cavity = remesh::bad_tets(s, moved_tets, options.dihedral_threshold);
    report.bad_tets = cavity.size();
    std::vector<TetId> added;
    if (!cavity.empty())
      {
        cavity = remesh::free_vertex_stars(s, cavity);
        remesh::grow_cavity(s, cavity, options.cavity_layers);
        const auto found = std::chrono::steady_clock::now();
        report.seconds_relax_and_find = std::chrono::duration<double>(found - start).count();
        auto parts = remesh_parts(s, cavity, options, report);
        report.seconds_cavities = std::chrono::duration<double>(std::chrono::steady_clock::now() - found).count();
        if (parts.empty())
          {
            for (const auto &[v, p] : undo) // nothing was committed: only the positions go back
              s.points[v] = p;
            report.status = RemeshStatus::failed;
            report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return report;
          }
        for (auto &[part, mesh] : parts)
          {
            ++report.cavities;
            report.cavity_tets += part.size();
            report.new_points += mesh.new_points.size();
            report.inner_constraints += mesh.inner_constraints;
            const auto n = remesh::stitch_cavity(s, part, mesh);
            added.insert(added.end(), n.begin(), n.end());
          }
        report.new_tets = added.size();
      }
    for (std::size_t k = 0; k < vertices.size(); ++k)
      s.surface.points[vertices[k]] = positions[k];
    // Optimise where the step left tets below the threshold: the new ones
    // and the moved neighbourhood, with the free vertices around them.
    std::vector<TetId> touched_tets = added;
    touched_tets.insert(touched_tets.end(), moved_tets.begin(), moved_tets.end());
    touched_tets = live(s, touched_tets);
    const auto optimizing = std::chrono::steady_clock::now();
    optimize_touched(s, touched_tets, options, report);
    report.seconds_optimize = std::chrono::duration<double>(std::chrono::steady_clock::now() - optimizing).count();
    touched_tets = live(s, touched_tets);
    // What is still below the threshold is taken up again by the next step.
    s.pending_bad = remesh::bad_tets(s, touched_tets, options.dihedral_threshold);
    added = std::move(touched_tets);
    report.worst_dihedral = worst_dihedral(s, added);
    if (report.worst_dihedral < options.dihedral_threshold)
      {
        report.status = RemeshStatus::quality_missed;
        report.reason = "worst dihedral angle " + std::to_string(report.worst_dihedral) + " below the threshold";
      }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }
} // namespace intact
