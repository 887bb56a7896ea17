#include <intact/mesh/vertex_star.h>
#include <intact/optimization/smooth_vertex.h>
#include <intact/relocation/relocate_point.h>
#include <intact/relocation/smart_laplacian.h>

namespace intact
{
  bool
  smooth_vertex(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch, FeasibleRegionSolver &solver)
  {
    scratch.clear();
    collect_vertex_star(mesh, v, scratch);
    StarBoundary star;
    star.faces.reserve(scratch.size());
    for (const TetId t : scratch)
      {
        if (mesh.is_ghost(t))
          return false;
        const auto &fv = tet_numbering::face_vertex[mesh.local_index(t, v)];
        star.faces.push_back({mesh.point(mesh.vertex(t, fv[0])), mesh.point(mesh.vertex(t, fv[1])),
                              mesh.point(mesh.vertex(t, fv[2]))});
      }
    const Point3 p = mesh.point(v);
    const double now = min_quality(star, p);
    if (const auto q = smart_laplacian(star, p); q && min_quality(star, *q) > now)
      {
        mesh.set_point(v, *q);
        return true;
      }
    // The Chebyshev centre (one LP, the largest ball in the feasible
    // region) rather than region vertices: CGAL 5.5's convex_hull_3, which
    // finds those, reads freed memory on some of these stars (valgrind on
    // tests/test_refinement.cc; CGAL issues 6543 and 8625).
    const Relocation r = relocate_point(star, p, solver, {false, RegionPoint::chebyshev_centre});
    if (r.status != Relocation::Status::moved || !(r.min_quality > now))
      return false;
    mesh.set_point(v, r.position);
    return true;
  }
} // namespace intact
