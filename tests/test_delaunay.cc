/**
 * Bowyer–Watson Delaunay on random and fully degenerate point sets.  Every
 * case ends with check_validity() (structure, exact positivity, local
 * Delaunay, convex hull) and an independent property: the Euler
 * characteristic of a ball, a brute-force empty-sphere test, independence
 * of the insertion order.
 */
#define BOOST_TEST_MODULE delaunay
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/delaunay/insert_point.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/check_validity.h>

#include "geometry/exact_predicates.h"

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace intact;
using namespace intact::testing;

namespace
{
  /// check_validity with every option, and the Euler characteristic of a ball.
  void
  require_delaunay(const TetMesh &mesh)
  {
    const ValidityReport r = check_validity(mesh, {.delaunay = true, .convex_hull = true});
    BOOST_TEST_INFO(r.summary());
    BOOST_REQUIRE(r.valid());
    BOOST_REQUIRE(r.n_real_tets > 0);
    BOOST_TEST(euler_characteristic(mesh) == 1);
  }

  /// Every real tet's circumsphere is empty of every other point.
  void
  require_globally_empty_spheres(const TetMesh &mesh)
  {
    std::size_t violations = 0;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      {
        if (mesh.is_deleted(t) || mesh.is_ghost(t))
          continue;
        const auto v = mesh.tet(t);
        for (VertexId x = 0; x < mesh.n_vertices(); ++x)
          if (mesh.vertex_tet(x) != invalid_tet && std::find(v.begin(), v.end(), x) == v.end() &&
              insphere_perturbed(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]),
                                 mesh.point(x)) > 0)
            ++violations;
      }
    BOOST_TEST(violations == 0u);
  }

  std::vector<Point3>
  shuffled(std::vector<Point3> p, unsigned seed)
  {
    std::mt19937 g(seed);
    std::shuffle(p.begin(), p.end(), g);
    return p;
  }
} // namespace

BOOST_AUTO_TEST_CASE(uniform_random_point_sets)
{
  for (const std::size_t n : {5u, 50u, 1000u, 20000u})
    {
      const auto points = random_points(n, 42 + unsigned(n));
      const DelaunayResult d = delaunay_tetrahedralize(points);
      require_delaunay(d.mesh);
      BOOST_TEST(d.duplicates.empty());
      for (VertexId v = 0; v < n; ++v)
        BOOST_REQUIRE(d.mesh.point(v) == points[v]); // vertex ids are input indices
      if (n <= 1000)
        require_globally_empty_spheres(d.mesh);
    }
}

BOOST_AUTO_TEST_CASE(grid_20x20x20)
{
  // Every cube of the grid has 8 cospherical corners: the tie-break alone
  // decides, so the result must still be valid and unique.
  const auto points = grid_points(20, 20, 20);
  const DelaunayResult d = delaunay_tetrahedralize(points);
  require_delaunay(d.mesh);
  // Volume check: the tets fill the 19^3 box exactly (integer coordinates,
  // so six times each volume is an exact integer).
  long double six_volume = 0;
  for (TetId t = 0; t < d.mesh.n_tet_slots(); ++t)
    if (!d.mesh.is_deleted(t) && !d.mesh.is_ghost(t))
      {
        const auto v = d.mesh.tet(t);
        const Point3 &a = d.mesh.point(v[0]), &b = d.mesh.point(v[1]), &c = d.mesh.point(v[2]),
                     &e = d.mesh.point(v[3]);
        const long double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
        const long double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
        const long double wx = e[0] - a[0], wy = e[1] - a[1], wz = e[2] - a[2];
        six_volume += ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
      }
  BOOST_TEST(double(six_volume) == 6.0 * 19 * 19 * 19);
}

BOOST_AUTO_TEST_CASE(result_does_not_depend_on_insertion_order)
{
  // The symbolic perturbation is one perturbation of the point set, so any
  // insertion order gives the same tets, even on a degenerate grid.
  const auto points = grid_points(6, 5, 4, 0.5);
  const auto reference = tets_by_coordinates(delaunay_tetrahedralize(points).mesh);
  for (unsigned seed = 1; seed <= 3; ++seed)
    {
      const auto p = shuffled(points, seed);
      BOOST_TEST((tets_by_coordinates(delaunay_tetrahedralize(p).mesh) == reference));
      DelaunayOptions unsorted;
      unsorted.spatial_sort = false;
      const DelaunayResult d = delaunay_tetrahedralize(p, unsorted);
      require_delaunay(d.mesh);
      BOOST_TEST((tets_by_coordinates(d.mesh) == reference));
    }
}

BOOST_AUTO_TEST_CASE(points_on_a_sphere)
{
  // All integer points of the sphere x^2 + y^2 + z^2 = 3^2 * 5^2: exactly
  // cospherical, then the same with the centre added.
  auto points = integer_sphere_points(225);
  BOOST_TEST_REQUIRE(points.size() > 100u);
  const DelaunayResult d = delaunay_tetrahedralize(points);
  require_delaunay(d.mesh);
  require_globally_empty_spheres(d.mesh);
  points.push_back({0, 0, 0});
  const DelaunayResult c = delaunay_tetrahedralize(points);
  require_delaunay(c.mesh);
  require_globally_empty_spheres(c.mesh);
}

BOOST_AUTO_TEST_CASE(coplanar_slabs)
{
  // Points on a few parallel planes (and a tilted one): coplanar and
  // cospherical subsets everywhere, many points in the plane of hull faces.
  std::vector<Point3> points;
  std::mt19937 g(9);
  std::uniform_int_distribution<int> u(0, 30);
  for (int layer = 0; layer < 4; ++layer)
    for (int i = 0; i < 300; ++i)
      points.push_back({u(g) * 0.125, u(g) * 0.125, layer * 0.5});
  for (int i = 0; i < 200; ++i)
    {
      const double x = u(g) * 0.125, y = u(g) * 0.125;
      points.push_back({x, y, 0.25 * x + 0.5 * y}); // a tilted plane through the slab
    }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const DelaunayResult d = delaunay_tetrahedralize(points);
  require_delaunay(d.mesh);
  require_globally_empty_spheres(d.mesh);
}

BOOST_AUTO_TEST_CASE(two_to_ten_points)
{
  std::mt19937 g(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t n = 2; n <= 10; ++n)
    {
      std::vector<Point3> p(n);
      for (auto &x : p)
        x = {u(g), u(g), u(g)};
      if (n < 4)
        {
          BOOST_CHECK_THROW(delaunay_tetrahedralize(p), DegenerateInputError);
          continue;
        }
      const DelaunayResult d = delaunay_tetrahedralize(p);
      require_delaunay(d.mesh);
      require_globally_empty_spheres(d.mesh);
      if (n == 4)
        BOOST_TEST(d.mesh.n_real_tets() == 1u);
    }
}

BOOST_AUTO_TEST_CASE(degenerate_sets_are_rejected_with_the_reason)
{
  auto message = [](const std::vector<Point3> &p) {
    try
      {
        delaunay_tetrahedralize(p);
      }
    catch (const DegenerateInputError &e)
      {
        return std::string(e.what());
      }
    return std::string("accepted");
  };
  BOOST_TEST(message({}).find("fewer than four") != std::string::npos);
  BOOST_TEST(message({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}).find("fewer than four") !=
             std::string::npos);
  BOOST_TEST(message({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {-1, -1, -1}}).find("collinear") !=
             std::string::npos);
  BOOST_TEST(message({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 7, 0}}).find("coplanar") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(duplicates_are_merged_or_rejected)
{
  auto points = random_points(500, 3);
  points.push_back(points[10]);  // 500 repeats 10
  points.push_back(points[200]); // 501 repeats 200
  points.push_back(points[10]);  // 502 repeats 10
  points.insert(points.begin(), points[499]); // 0 repeats (new) 500, i.e. old 499
  // After the insertion at the front, the groups are {0, 500}, {11, 501, 503}, {201, 502}.
  const DelaunayResult d = delaunay_tetrahedralize(points);
  require_delaunay(d.mesh);
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (const DuplicatePoint &dup : d.duplicates)
    {
      found.emplace_back(dup.index, dup.original);
      BOOST_TEST(dup.point == points[dup.index]);
      BOOST_TEST(d.mesh.vertex_tet(static_cast<VertexId>(dup.index)) == invalid_tet);
      BOOST_TEST(d.mesh.vertex_tet(static_cast<VertexId>(dup.original)) != invalid_tet);
    }
  const std::vector<std::pair<std::size_t, std::size_t>> expected = {{500, 0}, {501, 11}, {502, 201}, {503, 11}};
  BOOST_TEST(found == expected);

  DelaunayOptions reject;
  reject.duplicates = DuplicatePolicy::reject;
  try
    {
      delaunay_tetrahedralize(points, reject);
      BOOST_FAIL("duplicates were accepted");
    }
  catch (const DuplicatePointError &e)
    {
      BOOST_TEST(e.duplicates.size() == 4u);
      BOOST_TEST(std::string(e.what()).find("point 500 equals point 0") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(non_finite_coordinates_are_rejected_by_index)
{
  auto points = random_points(100, 5);
  points[37][1] = std::numeric_limits<double>::quiet_NaN();
  points[60][2] = std::numeric_limits<double>::infinity();
  try
    {
      delaunay_tetrahedralize(points);
      BOOST_FAIL("NaN accepted");
    }
  catch (const InvalidPointError &e)
    {
      BOOST_TEST(e.index == 37u);
      BOOST_TEST(std::string(e.what()).find("point 37") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(extreme_scales)
{
  for (const double scale : {1e-9, 1e9})
    {
      const auto points = random_points(2000, 8, scale);
      const DelaunayResult d = delaunay_tetrahedralize(points);
      require_delaunay(d.mesh);
    }
}

BOOST_AUTO_TEST_CASE(incremental_insertion_keeps_incident_tets)
{
  // insert_point() on its own (as the recovery module uses it) keeps every
  // vertex's incident tet valid after each insertion.
  auto points = random_points(200, 12);
  DelaunayResult d = delaunay_tetrahedralize(std::vector<Point3>(points.begin(), points.begin() + 100));
  InsertWorkspace ws;
  TetId hint = 0;
  while (d.mesh.is_deleted(hint))
    ++hint;
  for (std::size_t i = 100; i < points.size(); ++i)
    {
      const VertexId v = d.mesh.add_vertex(points[i]);
      const InsertResult r = insert_point(d.mesh, v, hint, ws);
      BOOST_REQUIRE(r.status == InsertResult::Status::inserted);
      hint = r.new_tet;
    }
  require_delaunay(d.mesh);
  // A point equal to an existing vertex is reported, and nothing changes.
  const VertexId dup = d.mesh.add_vertex(points[150]);
  const InsertResult r = insert_point(d.mesh, dup, hint, ws);
  BOOST_TEST((r.status == InsertResult::Status::duplicate));
  BOOST_TEST(r.existing_vertex == 150u);
  BOOST_TEST(d.mesh.vertex_tet(dup) == invalid_tet);
}

// The static box filters (geometry/exact_predicates.h) hold for points in
// their box only: insert_point() turns them off for good before it inserts
// a point outside, and the mesh stays Delaunay either way.
BOOST_AUTO_TEST_CASE(box_filters_turn_off_outside_their_box)
{
  auto points = random_points(300, 31);
  DelaunayResult d = delaunay_tetrahedralize(std::vector<Point3>(points.begin(), points.begin() + 100));
  InsertWorkspace ws;
  ws.filter_box = {Point3{0, 0, 0}, Point3{1, 1, 1}};
  ws.insphere_bound = exact::insphere_box_bound(ws.filter_box[0], ws.filter_box[1]);
  ws.orient_bound = exact::orient_box_bound(ws.filter_box[0], ws.filter_box[1]);
  BOOST_TEST_REQUIRE(ws.insphere_bound > 0);
  TetId hint = 0;
  while (d.mesh.is_deleted(hint))
    ++hint;
  for (std::size_t i = 100; i < points.size(); ++i)
    {
      if (i == 200)
        points[i] = {3, -2, 0.5}; // outside the box (and the hull)
      const InsertResult r = insert_point(d.mesh, d.mesh.add_vertex(points[i]), hint, ws);
      BOOST_REQUIRE(r.status == InsertResult::Status::inserted);
      hint = r.new_tet;
      BOOST_TEST_REQUIRE((ws.insphere_bound > 0) == (i < 200));
      BOOST_TEST_REQUIRE((ws.orient_bound > 0) == (i < 200));
    }
  require_delaunay(d.mesh);
}

BOOST_AUTO_TEST_CASE(same_input_same_output)
{
  const auto points = random_points(5000, 21);
  const DelaunayResult a = delaunay_tetrahedralize(points), b = delaunay_tetrahedralize(points);
  BOOST_REQUIRE(a.mesh.n_tet_slots() == b.mesh.n_tet_slots());
  for (TetId t = 0; t < a.mesh.n_tet_slots(); ++t)
    {
      BOOST_REQUIRE(a.mesh.tet(t) == b.mesh.tet(t));
      for (unsigned int f = 0; f < 4; ++f)
        BOOST_REQUIRE(a.mesh.neighbor(t, f) == b.mesh.neighbor(t, f));
    }
}

BOOST_AUTO_TEST_CASE(huge_cavity_takes_the_hash_linking)
{
  // The centre of exactly cospherical points conflicts with every tet: its
  // cavity has all 150 points on its boundary, beyond the dense half-edge
  // table (64 local vertices), so the new tets are linked through the hash.
  DelaunayResult d = delaunay_tetrahedralize(testing::integer_sphere_points(225));
  const std::size_t n_before = d.mesh.n_real_tets();
  InsertWorkspace ws;
  TetId hint = 0;
  while (d.mesh.is_deleted(hint))
    ++hint;
  const InsertResult r = insert_point(d.mesh, d.mesh.add_vertex({0, 0, 0}), hint, ws);
  BOOST_REQUIRE((r.status == InsertResult::Status::inserted));
  BOOST_TEST(r.n_removed >= n_before); // every real tet was in the cavity
  require_delaunay(d.mesh);
  require_globally_empty_spheres(d.mesh);
}

BOOST_AUTO_TEST_CASE(regression_cheese_five_points)
{
  // bug-insphere-1 (see test_predicates): these five points once gave a
  // non-Delaunay result and, in other orders, a broken mesh.
  const std::vector<Point3> p = {{0.043749999300000002, 0.0125000002, 0.03125},
                                 {0.043719999500000002, 0.0118869999, 0.0312799998},
                                 {0.0312799998, 0.0131130004, 0.0312799998},
                                 {0.0312799998, 0.0118869999, 0.0312799998},
                                 {0.03125, 0.0125000002, 0.03125}};
  DelaunayOptions unsorted;
  unsorted.spatial_sort = false;
  require_delaunay(delaunay_tetrahedralize(p, unsorted).mesh);
  require_delaunay(delaunay_tetrahedralize(p).mesh);
}
