// The quality measures of geometry/quality.h on tets whose values are known
// by hand: the regular tet, the trirectangular corner, a sliver, a cap, a
// needle and an inverted tet; and the mesh statistics built on them.
#define BOOST_TEST_MODULE quality
#include <intact/geometry/mesh_quality.h>
#include <intact/geometry/quality.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <random>

using namespace intact;

namespace
{
  const double pi = std::acos(-1.0);
  const Point3 r0{1, 1, 1}, r1{1, -1, -1}, r2{-1, 1, -1}, r3{-1, -1, 1}; // regular, edge 2 sqrt(2)
  bool
  positive(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    return signed_volume(a, b, c, d) > 0;
  }
} // namespace

BOOST_AUTO_TEST_CASE(regular_tet_is_one_everywhere)
{
  Point3 a = r0, b = r1, c = r2, d = r3;
  if (!positive(a, b, c, d))
    std::swap(b, c);
  BOOST_TEST(gamma_quality(a, b, c, d) == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(edge_ratio(a, b, c, d) == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(radius_ratio(a, b, c, d) == 1.0, boost::test_tools::tolerance(1e-12));
  // arccos(1/3) at every edge; circumradius sqrt(3), edge 2 sqrt(2).
  for (const double angle : dihedral_angles(a, b, c, d))
    BOOST_TEST(angle == std::acos(1.0 / 3) * 180 / pi, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(radius_edge_ratio(a, b, c, d) == std::sqrt(6.0) / 4, boost::test_tools::tolerance(1e-12));
  const Point3 x = circumcenter(a, b, c, d);
  for (const double xk : x)
    BOOST_TEST(std::abs(xk) < 1e-14);
}

BOOST_AUTO_TEST_CASE(trirectangular_corner)
{
  const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  BOOST_REQUIRE(positive(o, x, y, z));
  // V = 1/6, sum of squared edges 3 + 3 * 2 = 9: 72 sqrt(3) / 6 / 27.
  BOOST_TEST(gamma_quality(o, x, y, z) == 12 * std::sqrt(3.0) / 27, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(edge_ratio(o, x, y, z) == 1 / std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
  // inradius 3V / area = 0.5 / (1.5 + sqrt(3) / 2), circumradius sqrt(3) / 2.
  const double inradius = 0.5 / (1.5 + std::sqrt(3.0) / 2);
  BOOST_TEST(radius_ratio(o, x, y, z) == 3 * inradius / (std::sqrt(3.0) / 2), boost::test_tools::tolerance(1e-12));
  // Right angles at the three edges from the corner, arccos(1/sqrt(3)) at the others.
  const auto angle = dihedral_angles(o, x, y, z);
  for (int e = 0; e < 3; ++e)
    BOOST_TEST(angle[e] == 90.0, boost::test_tools::tolerance(1e-12));
  for (int e = 3; e < 6; ++e)
    BOOST_TEST(angle[e] == std::acos(1 / std::sqrt(3.0)) * 180 / pi, boost::test_tools::tolerance(1e-12));
  const Point3 c = circumcenter(o, x, y, z);
  for (const double ck : c)
    BOOST_TEST(ck == 0.5, boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(sliver_cap_and_needle)
{
  // Sliver: a square's corners lifted alternately by h: good edges, tiny angles.
  const double h = 1e-3;
  Point3 a{1, 0, h}, b{-1, 0, h}, c{0, 1, -h}, d{0, -1, -h};
  if (!positive(a, b, c, d))
    std::swap(c, d);
  BOOST_TEST(edge_ratio(a, b, c, d) > 0.7);
  BOOST_TEST(min_dihedral_angle(a, b, c, d) < 0.2);
  BOOST_TEST(radius_edge_ratio(a, b, c, d) < 1.0); // why the refinement also tests angles
  BOOST_TEST(gamma_quality(a, b, c, d) < 1e-2);
  // Cap: a point just above the centroid of an equilateral triangle; the
  // largest angle tends to 180 degrees.
  Point3 e{0, 0, 0}, f{1, 0, 0}, g{0.5, std::sqrt(3.0) / 2, 0}, top{0.5, std::sqrt(3.0) / 6, 1e-3};
  if (!positive(e, f, g, top))
    std::swap(e, f);
  const auto cap = dihedral_angles(e, f, g, top);
  BOOST_TEST(*std::max_element(cap.begin(), cap.end()) > 179.0);
  BOOST_TEST(radius_ratio(e, f, g, top) < 1e-2);
  // Needle: a long thin tet; the edge ratio shows it.
  Point3 n0{0, 0, 0}, n1{1e-2, 0, 0}, n2{0, 1e-2, 0}, n3{0, 0, 10};
  if (!positive(n0, n1, n2, n3))
    std::swap(n1, n2);
  BOOST_TEST(edge_ratio(n0, n1, n2, n3) < 1.1e-3);
  BOOST_TEST(radius_edge_ratio(n0, n1, n2, n3) > 100);
}

BOOST_AUTO_TEST_CASE(inverted_and_flat_tets)
{
  const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  BOOST_TEST(gamma_quality(o, y, x, z) < 0);
  BOOST_TEST(radius_ratio(o, y, x, z) == 0.0);
  BOOST_TEST(min_dihedral_angle(o, y, x, z) == 0.0);
  const Point3 w{1, 1, 0};
  BOOST_TEST(gamma_quality(o, x, y, w) == 0.0);
  BOOST_TEST(!std::isfinite(radius_edge_ratio(o, x, y, w)));
}

BOOST_AUTO_TEST_CASE(mesh_statistics_and_table_1_histogram)
{
  // The corner plus a sliver of known smallest angle.
  const double h = 1e-3;
  std::vector<Point3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {11, 10, h}, {9, 10, h}, {10, 11, -h},
                           {10, 9, -h}};
  std::vector<std::array<VertexId, 4>> tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  if (!positive(p[4], p[5], p[6], p[7]))
    std::swap(tets[1][2], tets[1][3]);
  const auto sliver = dihedral_angles(p[4], p[5], p[tets[1][2]], p[tets[1][3]]);
  const QualityStatistics q = measure_quality(p, tets);
  BOOST_TEST(q.tets == 2u);
  BOOST_TEST(q.dihedral_min == *std::min_element(sliver.begin(), sliver.end()));
  BOOST_TEST(q.dihedral_max == *std::max_element(sliver.begin(), sliver.end()));
  BOOST_TEST(q.gamma_min == gamma_quality(p[4], p[5], p[tets[1][2]], p[tets[1][3]]));
  BOOST_TEST(q.gamma_avg == (q.gamma_min + 12 * std::sqrt(3.0) / 27) / 2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q.dihedral_min_avg == (q.dihedral_min + std::acos(1 / std::sqrt(3.0)) * 180 / pi) / 2,
             boost::test_tools::tolerance(1e-12));
  // Table 1 counts angles below 0.3 k degrees, cumulatively.
  for (unsigned int k = 0; k < 10; ++k)
    {
      std::size_t expected = 0;
      for (const double angle : sliver)
        expected += angle < 0.3 * (k + 1);
      BOOST_TEST(q.sharp_angle_histogram[k] == expected);
    }
  BOOST_TEST(q.sharp_angle_histogram[0] >= 2u); // the sliver has at least two tiny angles
  std::size_t total = 0;
  for (const std::size_t n : q.dihedral_histogram)
    total += n;
  BOOST_TEST(total == 12u);
  BOOST_TEST(q.dihedral_histogram[90] == 3u);
  BOOST_TEST(measure_quality(p, {}).tets == 0u);
  BOOST_TEST(q.json_fields().find("\"sharp_angle_histogram\": [") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(dihedral_below_agrees_with_the_angle)
{
  const auto below = [](const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, double degrees) {
    return has_dihedral_below(a, b, c, d, std::cos(degrees * pi / 180));
  };
  // The regular tet: every angle is acos(1/3) = 70.53 degrees.
  BOOST_REQUIRE(positive(r0, r2, r1, r3));
  BOOST_TEST(below(r0, r2, r1, r3, 70.6));
  BOOST_TEST(!below(r0, r2, r1, r3, 70.5));
  // Flat and inverted tets are below any bound.
  BOOST_TEST(below({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, 1));
  BOOST_TEST(below(r0, r1, r2, r3, 1));
  // On a spread of shapes, the same answer as min_dihedral_angle() away from the bound.
  unsigned int checked = 0;
  for (int i = 1; i <= 40; ++i)
    for (const double bound : {5.0, 20.0, 45.0, 89.0})
      {
        const Point3 d{0.3, 0.2, 0.05 * i};
        const double angle = min_dihedral_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, d);
        if (std::abs(angle - bound) < 1e-6)
          continue;
        BOOST_TEST(below({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, d, bound) == (angle < bound));
        ++checked;
      }
  BOOST_TEST(checked > 150u);
}

BOOST_AUTO_TEST_CASE(dihedral_below_two_bounds_answers_as_each_alone)
{
  // PoorTetCache asks both of its bounds in one call: each answer must be
  // the single test's, also for flat, inverted and degenerate tets.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  const std::array<double, 2> cosines{std::cos(20 * pi / 180), std::cos(5 * pi / 180)};
  std::array<unsigned int, 2> below_count{0, 0};
  for (int i = 0; i < 2000; ++i)
    {
      std::array<Point3, 4> p;
      for (auto &x : p)
        x = {coordinate(random), coordinate(random), i % 10 == 0 ? 0.0 : coordinate(random)};
      if (i % 7 == 0)
        p[3] = p[2]; // two equal points: zero-length normals
      const auto both = has_dihedral_below(p[0], p[1], p[2], p[3], cosines);
      for (unsigned int k = 0; k < 2; ++k)
        {
          BOOST_TEST(both[k] == has_dihedral_below(p[0], p[1], p[2], p[3], cosines[k]));
          below_count[k] += both[k];
        }
    }
  // Both kinds of answer occur for both bounds, so the test can fail.
  BOOST_TEST(below_count[0] > 100u);
  BOOST_TEST(below_count[0] < 2000u);
  BOOST_TEST(below_count[1] > 100u);
  BOOST_TEST(below_count[1] < below_count[0]);
}
