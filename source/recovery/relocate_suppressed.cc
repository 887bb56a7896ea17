#include <intact/mesh/constraints.h>
#include <intact/mesh/vertex_star.h>

#include <algorithm>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/relocate_suppressed.h>
#include <intact/recovery/remesh_locked_point.h>

namespace intact
{
  StarBoundary
  star_boundary(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch)
  {
    StarBoundary star;
    scratch.clear();
    collect_vertex_star(mesh, v, scratch);
    for (const TetId t : scratch)
      {
        const unsigned int i = mesh.local_index(t, v);
        const auto &fv = tet_numbering::face_vertex[i];
        star.faces.push_back({mesh.point(mesh.vertex(t, fv[0])), mesh.point(mesh.vertex(t, fv[1])),
                              mesh.point(mesh.vertex(t, fv[2]))});
      }
    return star;
  }

  bool
  is_locked(TetMesh &mesh, const VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch)
  {
    return solver.solve(star_boundary(mesh, v, scratch), false).status != FeasibleRegion::Status::interior;
  }

  bool
  unlock_by_flips(TetMesh &mesh, const VertexId v, FeasibleRegionSolver &solver, unsigned int &n_flips,
                  const unsigned int max_flips)
  {
    std::vector<TetId> star, scratch;
    for (unsigned int tried = 0; tried < max_flips;)
      {
        star.clear();
        collect_vertex_star(mesh, v, star);
        bool flipped = false;
        // First the edges at v (edge removal) and the faces through v (2-3
        // flips); only if none goes, those of its link too: a needle link
        // face makes its tet flat wherever v goes (pipe.off).
        for (const bool link : {false, true})
          for (const TetId t : star)
            {
              if (flipped)
                break;
              const unsigned int i = mesh.local_index(t, v);
              for (unsigned int e = 0; e < 6 && !flipped; ++e)
                {
                  const auto &ev = tet_numbering::edge_vertex[e];
                  if (((ev[0] == i || ev[1] == i) == link) || is_edge_constrained(mesh, t, e))
                    continue;
                  flipped = remove_edge(mesh, t, e, -1.0, 16, true).status == FlipStatus::done;
                }
              for (unsigned int f = 0; f < 4 && !flipped; ++f)
                if ((f == i) == link && !mesh.is_ghost(t))
                  flipped = flip_23(mesh, make_face(t, f), true).status == FlipStatus::done;
            }
        if (!flipped)
          return false;
        ++n_flips;
        ++tried;
        if (!is_locked(mesh, v, solver, scratch))
          return true;
      }
    return false;
  }

  bool
  unlock_by_moving_neighbours(TetMesh &mesh, const BoundaryConstraints &bc, const VertexId v,
                              FeasibleRegionSolver &solver)
  {
    std::vector<TetId> star, scratch;
    collect_vertex_star(mesh, v, star);
    std::vector<VertexId> neighbours;
    for (const TetId t : star)
      for (const VertexId w : mesh.tet(t))
        if (w != v && w != infinite_vertex)
          {
            const auto it = bc.steiner_of_vertex.find(w);
            if (it != bc.steiner_of_vertex.end() && bc.steiner[it->second].state == SteinerState::interior)
              neighbours.push_back(w);
          }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    for (const VertexId w : neighbours)
      {
        // The middle of its region, not its best-quality spot: room for v.
        const StarBoundary sw = star_boundary(mesh, w, scratch);
        const Relocation r = relocate_point(sw, mesh.point(w), solver, {false, RegionPoint::barycentre});
        if (r.status == Relocation::Status::moved && is_valid_position(sw, r.position) &&
            min_quality(sw, r.position) >= min_relocated_quality)
          {
            mesh.set_point(w, r.position);
            if (!is_locked(mesh, v, solver, scratch))
              return true;
          }
      }
    return false;
  }

  bool
  unlock_by_restarring(TetMesh &mesh, const VertexId v, FeasibleRegionSolver &solver)
  {
    std::vector<TetId> star;
    collect_vertex_star(mesh, v, star);
    for (unsigned int layers = 1; layers <= 3; ++layers)
      {
        const CavityPoint c = best_cavity_point(mesh, star, layers, solver);
        if (!c.cavity.empty() && c.min_gamma >= min_relocated_quality &&
            insert_in_cavity(mesh, c.cavity, c.point, v) != invalid_vertex)
          return true;
      }
    return false;
  }

  RelocationRounds
  relocate_suppressed(TetMesh &mesh, BoundaryConstraints &bc, const std::vector<VertexId> &points,
                      FeasibleRegionSolver &solver, const RelocationOptions &options, const unsigned int max_rounds,
                      const bool remesh_locked)
  {
    RelocationRounds result;
    std::vector<TetId> scratch;
    std::vector<VertexId> pending;
    for (const VertexId v : points)
      {
        if (const StarBoundary star = star_boundary(mesh, v, scratch);
            is_valid_position(star, mesh.point(v)) && min_quality(star, mesh.point(v)) >= min_relocated_quality)
          bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
        else
          {
            pending.push_back(v);
            result.locked += is_locked(mesh, v, solver, scratch);
          }
      }
    // Unlocking costs LPs and flips for every pending point: a few passes
    // settle what they can, more only repeat the same refusals.
    constexpr unsigned int max_unlock_passes = 6;
    constexpr std::size_t max_points_to_remesh = 16;
    constexpr unsigned int max_unlock_tries = 24, max_remesh_tries = 3;
    unsigned int unlock_passes = 0;
    for (unsigned int round = 0; round < max_rounds && !pending.empty(); ++round)
      {
        // A round moves only the points unlocked when it starts (the
        // paper's iterations, Fig. 4 and 13): a locked point waits for the
        // round after its neighbours have moved.
        std::vector<VertexId> still, unlocked;
        for (const VertexId v : pending)
          (is_locked(mesh, v, solver, scratch) ? still : unlocked).push_back(v);
        for (const VertexId v : unlocked)
          {
            const StarBoundary star = star_boundary(mesh, v, scratch);
            const Relocation r = relocate_point(star, mesh.point(v), solver, options);
            // Positive under exact predicates is not enough: a point moved by
            // 1e-16 is still on the boundary for every solver (its tets'
            // volumes round to zero or below).  It waits, as a locked one.
            if (r.status != Relocation::Status::moved || !is_valid_position(star, r.position) ||
                min_quality(star, r.position) < min_relocated_quality)
              {
                still.push_back(v);
                continue;
              }
            mesh.set_point(v, r.position);
            bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
            (r.method == Relocation::Method::laplacian ? result.by_laplacian : result.by_linear_programming) += 1;
          }
        if (still.size() == pending.size())
          {
            // No point moved.  A locked point that can collapse onto a
            // neighbour leaves the mesh; the others try to get room from
            // their neighbours, then from face swaps (§4).
            if (++unlock_passes > max_unlock_passes)
              break;
            bool unlocked = false;
            std::vector<VertexId> kept;
            for (const VertexId v : still)
              if (collapse_point(mesh, v).done)
                {
                  bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
                  ++result.collapsed;
                  unlocked = true;
                }
              else
                kept.push_back(v);
            // Meshing a neighbourhood again costs a recovery each: it is for
            // the last few points, not for hundreds (CAD planes, which it
            // does not rescue anyway).
            const bool remesh = remesh_locked && kept.size() <= max_points_to_remesh;
            for (const VertexId v : kept)
              {
                if (mesh.vertex_tet(v) == invalid_tet) // remeshed away with a neighbour's cavity
                  continue;
                SteinerPoint &s = bc.steiner[bc.steiner_of_vertex.at(v)];
                if (++s.unlock_tries > max_unlock_tries)
                  continue;
                std::vector<VertexId> removed;
                const bool done = unlock_by_moving_neighbours(mesh, bc, v, solver) ||
                                  unlock_by_flips(mesh, v, solver, result.face_swaps) ||
                                  unlock_by_restarring(mesh, v, solver) ||
                                  (remesh && ++s.remesh_tries <= max_remesh_tries && bc.remesh_budget > 0 &&
                                   (--bc.remesh_budget, remesh_locked_point(mesh, bc, v, removed)));
                for (const VertexId x : removed)
                  bc.steiner[bc.steiner_of_vertex.at(x)].state = SteinerState::interior;
                result.remeshed += !removed.empty();
                unlocked = done || unlocked;
              }
            if (!unlocked)
              break;
            kept.erase(std::remove_if(kept.begin(), kept.end(),
                                      [&](const VertexId x) { return mesh.vertex_tet(x) == invalid_tet; }),
                       kept.end());
            pending.swap(kept);
            continue;
          }
        ++result.iterations;
        pending.swap(still);
      }
    result.remaining = pending;
    return result;
  }
} // namespace intact
