#include <intact/mesh/vertex_star.h>
#include <intact/optimization/climb_after_neighbour.h>
#include <intact/optimization/climb_vertex.h>

#include "optimization/tet_angle.h"

#include <algorithm>
#include <functional>
#include <utility>

namespace intact
{
  bool
  climb_after_neighbour(TetMesh &mesh, const VertexId u, const TetId t, const VertexId n_fixed,
                        std::vector<TetId> &changed)
  {
    // On structured_plate.off the two worst tets, 14.34 degrees, shared u;
    // the other's free vertex alone could raise its star to 18.6 degrees
    // (doc/quality.md, session 24).  The poorest tets are what hold u.
    constexpr std::size_t n_holding = 3;
    changed.clear();
    collect_vertex_star(mesh, u, changed);
    std::vector<std::pair<double, TetId>> ranked;
    for (const TetId s : changed)
      if (s != t && !mesh.is_ghost(s))
        ranked.push_back({internal::tet_min_dihedral_cosine(mesh, s), s});
    std::sort(ranked.begin(), ranked.end(), std::greater<>()); // largest cosine: smallest angle
    std::vector<VertexId> neighbours;
    for (std::size_t i = 0; i < ranked.size() && i < n_holding; ++i)
      for (const VertexId w : mesh.tet(ranked[i].second))
        if (w != u && w >= n_fixed && std::find(neighbours.begin(), neighbours.end(), w) == neighbours.end())
          neighbours.push_back(w);
    const double cos_t = internal::tet_min_dihedral_cosine(mesh, t);
    std::vector<TetId> other;
    for (const VertexId w : neighbours)
      {
        mesh.begin_journal();
        // A climb moves only its vertex, and leaves its star in the scratch.
        if (climb_vertex(mesh, w, other) && climb_vertex(mesh, u, changed))
          {
            changed.insert(changed.end(), other.begin(), other.end());
            std::sort(changed.begin(), changed.end());
            changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
            // Implied where t is the mesh's poorest, as in raise_worst_tets();
            // elsewhere w's star may hold poorer tets than t, which its climb
            // raises past t's angle only in part.
            bool above = true;
            for (const TetId s : changed)
              above = above && (mesh.is_ghost(s) || internal::tet_min_dihedral_cosine(mesh, s) < cos_t);
            if (above)
              {
                mesh.end_journal();
                return true;
              }
          }
        mesh.rollback();
      }
    return false;
  }
} // namespace intact
