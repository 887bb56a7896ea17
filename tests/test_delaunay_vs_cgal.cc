/**
 * intact's Delaunay against CGAL's Delaunay_triangulation_3 on points in
 * general position (where the Delaunay tetrahedralization is unique): the
 * same number of finite tets and the same set of tets.
 */
#define BOOST_TEST_MODULE delaunay_vs_cgal
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/check_validity.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <set>

using namespace intact;

namespace
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb>;
  using Cgal_dt = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

  using TetSet = std::set<std::array<VertexId, 4>>;

  TetSet
  cgal_tets(const std::vector<Point3> &points)
  {
    std::vector<std::pair<Kernel::Point_3, std::uint32_t>> input;
    for (std::uint32_t i = 0; i < points.size(); ++i)
      input.emplace_back(Kernel::Point_3(points[i][0], points[i][1], points[i][2]), i);
    const Cgal_dt dt(input.begin(), input.end());
    BOOST_REQUIRE(dt.is_valid());
    TetSet s;
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      {
        std::array<VertexId, 4> v;
        for (int i = 0; i < 4; ++i)
          v[i] = c->vertex(i)->info();
        std::sort(v.begin(), v.end());
        s.insert(v);
      }
    return s;
  }

  TetSet
  intact_tets(const TetMesh &mesh)
  {
    TetSet s;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        {
          auto v = mesh.tet(t);
          std::sort(v.begin(), v.end());
          s.insert(v);
        }
    return s;
  }
} // namespace

BOOST_AUTO_TEST_CASE(same_tets_as_cgal)
{
  for (const std::size_t n : {10u, 100u, 2000u, 50000u})
    {
      const auto points = testing::random_points(n, 1000 + unsigned(n));
      const DelaunayResult d = delaunay_tetrahedralize(points);
      BOOST_TEST_REQUIRE(check_validity(d.mesh, {.delaunay = true, .convex_hull = true}).valid());
      const TetSet mine = intact_tets(d.mesh), theirs = cgal_tets(points);
      BOOST_TEST(mine.size() == theirs.size());
      BOOST_TEST((mine == theirs));
      BOOST_TEST(d.mesh.n_real_tets() == mine.size()); // no tet listed twice
    }
}

BOOST_AUTO_TEST_CASE(same_tets_as_cgal_in_a_thin_slab)
{
  // General position but strongly anisotropic: long, thin tets and many
  // points near the hull.
  auto points = testing::random_points(5000, 77);
  for (auto &p : points)
    p[2] *= 1e-3;
  const DelaunayResult d = delaunay_tetrahedralize(points);
  BOOST_TEST_REQUIRE(check_validity(d.mesh, {.delaunay = true, .convex_hull = true}).valid());
  BOOST_TEST((intact_tets(d.mesh) == cgal_tets(points)));
}
