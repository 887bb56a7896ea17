#include <intact/mesh/vertex_star.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/relocate_in_cavity.h>

#include "optimization/cavity_edges.h"
#include "optimization/tet_angle.h"

namespace intact
{
  bool
  relocate_in_cavity(TetMesh &mesh, const VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch)
  {
    scratch.clear();
    collect_vertex_star(mesh, v, scratch);
    for (const TetId t : scratch)
      if (mesh.is_ghost(t))
        return false;
    // The star opened at its sharpest edge, a whole edge star at a time,
    // until a cone over it could beat its worst tet: a sliver of the star
    // makes an edge of the star's boundary as sharp as itself, and no
    // position of v in the star can do better there.
    std::vector<TetId> cavity = scratch;
    internal::CavityAngles angles;
    for (unsigned int k = 0; k < 6 && cavity.size() <= 96; ++k)
      {
        angles.update(mesh, cavity);
        const internal::SharpEdge sharp = angles.sharpest();
        const double worst = angles.worst_min_dihedral();
        if (sharp.bound + 1e-9 >= worst)
          {
            const CavityPoint c = best_cavity_point(mesh, cavity, 0, solver, 96, false);
            if (!c.cavity.empty() && c.min_dihedral > worst)
              return insert_in_cavity(mesh, c.cavity, c.point, v) == v;
          }
        if (internal::add_edge_star(mesh, cavity, sharp.a, sharp.b) == 0)
          break;
      }
    return false;
  }
} // namespace intact
