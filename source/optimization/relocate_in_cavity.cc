#include <intact/mesh/vertex_star.h>
#include <intact/optimization/climb_vertex.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/relocate_in_cavity.h>

#include "optimization/cavity_edges.h"
#include "optimization/interior_star.h"
#include "optimization/tet_angle.h"

namespace intact
{
  namespace
  {
    /**
     * @p v moved to @p p as the apex of @p cavity, then climbed; kept if its
     * new star's worst dihedral angle beats @p worst, else taken back.
     */
    bool
    move_and_climb(TetMesh &mesh, const std::vector<TetId> &cavity, const Point3 &p, const VertexId v,
                   const double worst, std::vector<TetId> &scratch)
    {
      mesh.begin_journal();
      if (insert_in_cavity(mesh, cavity, p, v) == v)
        {
          // The centre of the largest ball is where the cone has room, not
          // where its worst angle peaks; each climb ends at a local peak.
          for (unsigned int i = 0; i < 8 && climb_vertex(mesh, v, scratch); ++i)
            {
            }
          internal::collect_interior_star(mesh, v, scratch);
          if (internal::worst_min_dihedral(mesh, scratch) > worst)
            {
              mesh.end_journal();
              return true;
            }
        }
      mesh.rollback();
      return false;
    }
  } // namespace

  bool
  relocate_in_cavity(TetMesh &mesh, const VertexId v, FeasibleRegionSolver &solver, std::vector<TetId> &scratch,
                     const bool climb)
  {
    if (!internal::collect_interior_star(mesh, v, scratch))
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
            // With the climb, the first such cavity only: on the corpus the
            // larger ones raised no worst angle further, and this one try is
            // what the last step pays where nothing helps (once per model).
            if (climb)
              return !c.cavity.empty() && move_and_climb(mesh, c.cavity, c.point, v, worst, scratch);
            if (!c.cavity.empty() && c.min_dihedral > worst)
              return insert_in_cavity(mesh, c.cavity, c.point, v) == v;
          }
        if (internal::add_edge_star(mesh, cavity, sharp.a, sharp.b) == 0)
          break;
      }
    return false;
  }
} // namespace intact
