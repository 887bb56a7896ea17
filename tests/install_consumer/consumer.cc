// Builds against the installed headers and library alone: a Delaunay
// tetrahedralization of the corners of a cube plus its centre, checked.
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/check_validity.h>

#include <cstdio>

int
main()
{
  std::vector<intact::Point3> points;
  for (int i = 0; i < 8; ++i)
    points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  points.push_back({0.5, 0.5, 0.5});
  const intact::DelaunayResult d = intact::delaunay_tetrahedralize(points);
  const intact::ValidityReport r = intact::check_validity(d.mesh, {.delaunay = true, .convex_hull = true});
  std::printf("%s\n", r.summary().c_str());
  return r.valid() && r.n_real_tets == 12 ? 0 : 1;
}
