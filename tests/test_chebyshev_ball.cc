/**
 * The Chebyshev LP solved by chebyshev_ball() (relocation/chebyshev_ball.h):
 * regions whose largest ball is known by hand, an empty region, a vertex
 * where many planes meet (degenerate pivots), and thousands of random stars
 * solved by both of FeasibleRegionSolver's methods, whose radii must agree
 * with GLPK's.
 */
#define BOOST_TEST_MODULE chebyshev_ball
#include <intact/geometry/predicates.h>
#include <intact/relocation/chebyshev_ball.h>
#include <intact/relocation/feasible_region.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <cmath>
#include <random>

using namespace intact;

namespace
{
  /// The six faces of the box [lo, hi]^3 as inward half-spaces.
  std::vector<HalfSpace>
  box(const double lo, const double hi)
  {
    std::vector<HalfSpace> h;
    for (int k = 0; k < 3; ++k)
      {
        std::array<double, 3> e{0, 0, 0};
        e[k] = 1;
        h.push_back({e, lo});
        e[k] = -1;
        h.push_back({e, -hi});
      }
    return h;
  }

  /// The signed distance from @p x to the plane of @p s.
  double
  distance(const HalfSpace &s, const std::array<double, 3> &x)
  {
    const double length = std::sqrt(s.normal[0] * s.normal[0] + s.normal[1] * s.normal[1] + s.normal[2] * s.normal[2]);
    return (s.normal[0] * x[0] + s.normal[1] * x[1] + s.normal[2] * x[2] - s.offset) / length;
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_cube_holds_the_ball_at_its_centre)
{
  for (const std::array<double, 3> start : {std::array<double, 3>{0, 0, 0}, {0.9, 0.1, 0.5}, {7, -3, 2}})
    {
      const ChebyshevBall b = chebyshev_ball(box(0, 1), 3, start);
      BOOST_TEST(b.radius == 0.5, boost::test_tools::tolerance(1e-14));
      for (int k = 0; k < 3; ++k)
        BOOST_TEST(b.centre[k] == 0.5, boost::test_tools::tolerance(1e-14));
    }
}

BOOST_AUTO_TEST_CASE(the_corner_tetrahedron_has_its_inradius)
{
  // x, y, z >= 0 and x + y + z <= 1: the inradius is 1 / (3 + sqrt 3), at (r, r, r).
  std::vector<HalfSpace> h = {{{1, 0, 0}, 0}, {{0, 1, 0}, 0}, {{0, 0, 1}, 0}, {{-1, -1, -1}, -1}};
  const std::vector<HalfSpace> outer = box(-2, 2);
  h.insert(h.end(), outer.begin(), outer.end());
  const double r = 1 / (3 + std::sqrt(3.0));
  const ChebyshevBall b = chebyshev_ball(h, 3, {1.5, -1, 0.3});
  BOOST_TEST(b.radius == r, boost::test_tools::tolerance(1e-13));
  for (int k = 0; k < 3; ++k)
    BOOST_TEST(b.centre[k] == r, boost::test_tools::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(a_triangle_in_two_dimensions)
{
  // The right triangle (0,0), (4,0), (0,3): inradius (3 + 4 - 5) / 2 = 1 at (1, 1).
  std::vector<HalfSpace> h = {{{0, 1, 0}, 0}, {{1, 0, 0}, 0}, {{-3, -4, 0}, -12}};
  for (const double s : {10.0, -10.0})
    {
      h.push_back({{1, 0, 0}, -std::abs(s)});
      h.push_back({{0, 1, 0}, -std::abs(s)});
    }
  const ChebyshevBall b = chebyshev_ball(h, 2, {3, 3, 0});
  BOOST_TEST(b.radius == 1.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(b.centre[0] == 1.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(b.centre[1] == 1.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(b.centre[2] == 0.0);
}

BOOST_AUTO_TEST_CASE(an_empty_region_has_a_negative_radius)
{
  // x >= 0.6 and x <= 0.4: the best ball is "radius -0.1" at x = 0.5.
  std::vector<HalfSpace> h = box(-1, 1);
  h.push_back({{1, 0, 0}, 0.6});
  h.push_back({{-1, 0, 0}, -0.4});
  const ChebyshevBall b = chebyshev_ball(h, 3, {0, 0, 0});
  BOOST_TEST(b.radius == -0.1, boost::test_tools::tolerance(1e-13));
  BOOST_TEST(b.centre[0] == 0.5, boost::test_tools::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(a_vertex_of_many_planes_does_not_make_it_cycle)
{
  // A pyramid of 24 side planes at 45 degrees through the apex (0, 0, 1)
  // on the base z >= 0, started at the apex itself, where every side plane
  // is tight: each step there is a degenerate pivot.
  std::vector<HalfSpace> h = box(-3, 3);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 24; ++i)
    {
      const double a = 2 * pi * i / 24;
      // -cos a x - sin a y - z >= -1: the apex is on every plane.
      h.push_back({{-std::cos(a), -std::sin(a), -1}, -1});
    }
  h.push_back({{0, 0, 1}, 0});
  const ChebyshevBall b = chebyshev_ball(h, 3, {0, 0, 1});
  // By symmetry the ball is on the axis at height c with radius c, and
  // every side plane is (1 - c) / sqrt 2 from it: c = 1 / (1 + sqrt 2).
  BOOST_TEST(b.radius == 1 / (1 + std::sqrt(2.0)), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(b.centre[2] == b.radius, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(b.steps < 200u);
}

BOOST_AUTO_TEST_CASE(nearly_parallel_planes_neither_stop_it_nor_cost_the_radius)
{
  // Each face of the unit cube three times more, tilted by up to 1e-8 and
  // moved by up to 1e-9, as two triangles of a nearly flat face are.
  std::mt19937 g(5);
  std::uniform_real_distribution<double> tilt(-1e-8, 1e-8), shift(-1e-9, 1e-9), at(-2, 3);
  std::vector<HalfSpace> h = box(0, 1);
  for (int copy = 0; copy < 3; ++copy)
    for (std::size_t i = 0; i < 6; ++i)
      {
        HalfSpace s = h[i];
        for (double &x : s.normal)
          x += tilt(g);
        s.offset += shift(g);
        h.push_back(s);
      }
  for (int trial = 0; trial < 50; ++trial)
    {
      const ChebyshevBall b = chebyshev_ball(h, 3, {at(g), at(g), at(g)});
      BOOST_TEST_INFO("trial " << trial);
      BOOST_TEST(std::abs(b.radius - 0.5) < 1e-7);
      for (const HalfSpace &s : h)
        BOOST_TEST(distance(s, b.centre) >= b.radius - 1e-15);
    }
}

BOOST_AUTO_TEST_CASE(random_stars_give_glpks_radius)
{
  // Radial stars, valid and with faces turned over (empty or thin regions),
  // solved by both methods: the same inradius, and the active set's centre
  // at least that far from every plane.
  std::mt19937 g(77);
  std::uniform_real_distribution<double> pick(0, 1);
  FeasibleRegionSolver glpk(FeasibleRegionSolver::Method::glpk);
  FeasibleRegionSolver active_set(FeasibleRegionSolver::Method::active_set);
  int interior = 0, locked = 0;
  for (int trial = 0; trial < 2000; ++trial)
    {
      const SurfaceMesh s = testing::bumpy_surface(trial % 4 == 0 ? 2 : 1, static_cast<unsigned int>(trial));
      StarBoundary star;
      const double flip = trial % 3 == 0 ? 0.0 : 0.05 * (trial % 5);
      for (const auto &t : s.triangles)
        {
          Triangle3 f{s.points[t[0]], s.points[t[1]], s.points[t[2]]};
          if (orient3d(f[0], f[1], f[2], Point3{0, 0, 0}) < 0)
            std::swap(f[1], f[2]);
          if (pick(g) < flip)
            std::swap(f[1], f[2]);
          star.faces.push_back(f);
        }
      const FeasibleRegion a = glpk.solve(star, false), b = active_set.solve(star, false);
      BOOST_TEST_INFO("trial " << trial << ": " << a.reason << " / " << b.reason);
      BOOST_REQUIRE(std::isfinite(a.inradius));
      BOOST_REQUIRE(std::isfinite(b.inradius));
      // The stars are of size 1; a flat region's radius is rounding (1e-16)
      // from either solver, so the difference is absolute.
      BOOST_TEST(std::abs(a.inradius - b.inradius) < 1e-9);
      BOOST_TEST((a.status == b.status));
      if (b.status == FeasibleRegion::Status::interior)
        {
          BOOST_TEST(is_valid_position(star, b.chebyshev_centre));
          for (const Triangle3 &f : star.faces)
            {
              const std::array<double, 3> e1{f[1][0] - f[0][0], f[1][1] - f[0][1], f[1][2] - f[0][2]},
                e2{f[2][0] - f[0][0], f[2][1] - f[0][1], f[2][2] - f[0][2]};
              const HalfSpace plane{{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                     e1[0] * e2[1] - e1[1] * e2[0]},
                                    0};
              HalfSpace at = plane;
              at.offset = plane.normal[0] * f[0][0] + plane.normal[1] * f[0][1] + plane.normal[2] * f[0][2];
              BOOST_TEST(distance(at, b.chebyshev_centre) >= b.inradius * (1 - 1e-9));
            }
        }
      interior += b.status == FeasibleRegion::Status::interior;
      locked += b.status == FeasibleRegion::Status::locked;
    }
  // Both kinds of region were met.
  BOOST_TEST(interior > 100);
  BOOST_TEST(locked > 100);
}
