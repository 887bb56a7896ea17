#include <intact/mesh/vertex_star.h>
#include <intact/recovery/relocate_suppressed.h>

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

  RelocationRounds
  relocate_suppressed(TetMesh &mesh, BoundaryConstraints &bc, const std::vector<VertexId> &points,
                      FeasibleRegionSolver &solver, const RelocationOptions &options, const unsigned int max_rounds)
  {
    RelocationRounds result;
    std::vector<TetId> scratch;
    std::vector<VertexId> pending;
    for (const VertexId v : points)
      {
        if (is_valid_position(star_boundary(mesh, v, scratch), mesh.point(v)))
          bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
        else
          {
            pending.push_back(v);
            result.locked += is_locked(mesh, v, solver, scratch);
          }
      }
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
            if (r.status != Relocation::Status::moved || !is_valid_position(star, r.position))
              {
                still.push_back(v);
                continue;
              }
            mesh.set_point(v, r.position);
            bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
            (r.method == Relocation::Method::laplacian ? result.by_laplacian : result.by_linear_programming) += 1;
          }
        if (still.size() == pending.size())
          break;
        ++result.iterations;
        pending.swap(still);
      }
    result.remaining = pending;
    return result;
  }
} // namespace intact
