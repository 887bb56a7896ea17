#include <intact/geometry/quality.h>
#include <intact/optimization/smooth_vertex.h>
#include <intact/relocation/relocate_point.h>
#include <intact/relocation/smart_laplacian.h>

#include "optimization/interior_star.h"

namespace intact
{
  bool
  smooth_vertex(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch, FeasibleRegionSolver &solver)
  {
    const std::optional<StarBoundary> interior = internal::interior_star(mesh, v, scratch);
    if (!interior)
      return false;
    const StarBoundary &star = *interior;
    // Both tries are judged by the worst dihedral angle of the star, the
    // objective of the whole optimisation (gamma alone let a move trade a
    // needle for a sliver: hole.off went from 9.3 to 1.2 degrees).
    const Point3 p = mesh.point(v);
    const double cosine_now = min_dihedral_cosine(star, p);
    const double now = star.faces.empty() ? 180 : dihedral_degrees(cosine_now);
    if (const auto q = smart_laplacian(star, p); q && min_dihedral_exceeds(star, *q, now, cosine_now))
      {
        mesh.set_point(v, *q);
        return true;
      }
    // The Chebyshev centre (one LP, the largest ball in the feasible
    // region) rather than the region's vertices, which come from CGAL's
    // convex_hull_3: with them, two refinements of the same mesh in one
    // process differed (tests/test_refinement.cc), and valgrind reported
    // reads of freed list nodes in the hull (CGAL issues 6543, 8625).
    // valgrind ignores the rounding modes of CGAL's interval filters, so
    // that report alone proves little, and ASan found nothing on the
    // corpus; the non-determinism was real.  See doc/quality.md.
    const Relocation r = relocate_point(star, p, solver, {false, RegionPoint::chebyshev_centre});
    if (r.status != Relocation::Status::moved || !min_dihedral_exceeds(star, r.position, now, cosine_now))
      return false;
    mesh.set_point(v, r.position);
    return true;
  }
} // namespace intact
