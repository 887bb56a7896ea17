/**
 * Exact predicates against an independent exact reference: on small integer
 * coordinates the determinants are computed exactly in __int128, so every
 * sign (including the many zeros of grid input) can be checked.
 */
#define BOOST_TEST_MODULE predicates
#include <intact/geometry/order_around_edge.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>

#include "geometry/exact_predicates.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace intact;
using i128 = __int128;

namespace
{
  int
  sign(i128 x)
  {
    return (x > 0) - (x < 0);
  }

  i128
  det3(i128 a, i128 b, i128 c, i128 d, i128 e, i128 f, i128 g, i128 h, i128 i)
  {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  }

  i128
  orient_exact(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    auto D = [&](const Point3 &p, int k) { return i128(p[k]) - i128(a[k]); };
    return det3(D(b, 0), D(b, 1), D(b, 2), D(c, 0), D(c, 1), D(c, 2), D(d, 0), D(d, 1), D(d, 2));
  }

  /// det of the 4x4 matrix with rows (m[r][0..3]).
  i128
  det4(const i128 m[4][4])
  {
    i128 s = 0;
    for (int c = 0; c < 4; ++c)
      {
        i128 minor[3][3];
        for (int r = 1; r < 4; ++r)
          for (int k = 0, kk = 0; k < 4; ++k)
            if (k != c)
              minor[r - 1][kk++] = m[r][k];
        const i128 d = det3(minor[0][0], minor[0][1], minor[0][2], minor[1][0], minor[1][1], minor[1][2],
                            minor[2][0], minor[2][1], minor[2][2]);
        s += (c % 2 == 0 ? 1 : -1) * m[0][c] * d;
      }
    return s;
  }

  /// The lifted 5x5 determinant with rows (x, y, z, w, 1), expanded along w:
  /// D = sum_i w_i * C_i with C_i the cofactors.  Returns the cofactors.
  std::array<i128, 5>
  lift_cofactors(const Point3 *p[5])
  {
    std::array<i128, 5> C;
    for (int i = 0; i < 5; ++i)
      {
        i128 m[4][4];
        for (int r = 0, rr = 0; r < 5; ++r)
          if (r != i)
            {
              m[rr][0] = i128((*p[r])[0]);
              m[rr][1] = i128((*p[r])[1]);
              m[rr][2] = i128((*p[r])[2]);
              m[rr][3] = 1;
              ++rr;
            }
        C[i] = ((i + 3) % 2 == 0 ? 1 : -1) * det4(m);
      }
    return C;
  }

  i128
  lift(const Point3 &p)
  {
    return i128(p[0]) * i128(p[0]) + i128(p[1]) * i128(p[1]) + i128(p[2]) * i128(p[2]);
  }

  /// Sign of the lifted determinant, calibrated so that +1 means inside a
  /// positive tet; with perturbation w_i += eps^rank(i), rank by
  /// lexicographic order (largest point most perturbed).
  int
  insphere_reference(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const Point3 &e,
                     bool perturbed)
  {
    const Point3 *p[5] = {&a, &b, &c, &d, &e};
    const auto C = lift_cofactors(p);
    i128 D = 0;
    for (int i = 0; i < 5; ++i)
      D += lift(*p[i]) * C[i];
    // Calibration: for the positive tet (0,0,0),(1,0,0),(0,1,0),(0,0,1) and
    // its inside point (1/4,1/4,1/4) scaled by 4, D is negative (computed
    // below in a test); so "inside" is -sign(D).
    if (D != 0 || !perturbed)
      return -sign(D);
    int order[5] = {0, 1, 2, 3, 4};
    std::sort(order, order + 5, [&](int i, int j) { return lexicographically_less(*p[j], *p[i]); });
    for (int k : order)
      if (C[k] != 0)
        return -sign(C[k]);
    return 0;
  }

  Point3
  random_grid_point(std::mt19937 &g, int n)
  {
    std::uniform_int_distribution<int> u(0, n - 1);
    return {double(u(g)), double(u(g)), double(u(g))};
  }
} // namespace

BOOST_AUTO_TEST_CASE(orientation_convention)
{
  const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  BOOST_TEST(orient3d(o, x, y, z) == 1);
  BOOST_TEST(orient3d(o, y, x, z) == -1);
  BOOST_TEST(orient3d(o, x, y, Point3{3, 5, 0}) == 0);
}

BOOST_AUTO_TEST_CASE(insphere_convention)
{
  const Point3 o{0, 0, 0}, x{4, 0, 0}, y{0, 4, 0}, z{0, 0, 4};
  BOOST_TEST(insphere(o, x, y, z, Point3{1, 1, 1}) == 1);
  BOOST_TEST(insphere(o, x, y, z, Point3{4, 4, 4}) == 0); // antipode of o
  BOOST_TEST(insphere(o, x, y, z, Point3{9, 9, 9}) == -1);
  BOOST_TEST(insphere(o, y, x, z, Point3{1, 1, 1}) == -1); // flips with orientation
  // The reference's calibration: inside is -sign(D).
  BOOST_TEST(insphere_reference(o, x, y, z, Point3{1, 1, 1}, false) == 1);
}

BOOST_AUTO_TEST_CASE(orient3d_matches_exact_integer_determinant)
{
  std::mt19937 g(7);
  int zeros = 0;
  for (int trial = 0; trial < 200000; ++trial)
    {
      const int n = trial % 2 ? 4 : 1 << 20;
      const Point3 a = random_grid_point(g, n), b = random_grid_point(g, n), c = random_grid_point(g, n),
                   d = random_grid_point(g, n);
      const int expected = sign(orient_exact(a, b, c, d));
      zeros += expected == 0;
      BOOST_REQUIRE_EQUAL(orient3d(a, b, c, d), expected);
    }
  BOOST_TEST(zeros > 10000); // the small grid is full of coplanar quadruples
}

BOOST_AUTO_TEST_CASE(orient3d_exact_where_doubles_cancel)
{
  // Points on the plane z = x + y at a large offset: exactly coplanar, yet
  // a naive double determinant suffers catastrophic cancellation.
  std::mt19937 g(11);
  std::uniform_int_distribution<int> u(-1000, 1000);
  const double big = 1e15;
  for (int trial = 0; trial < 20000; ++trial)
    {
      Point3 p[4];
      for (auto &q : p)
        {
          const double x = big + u(g), y = big + u(g);
          q = {x, y, x + y};
        }
      BOOST_REQUIRE_EQUAL(orient3d(p[0], p[1], p[2], p[3]), 0);
      Point3 lifted = p[3];
      lifted[2] = std::nextafter(lifted[2], 1e300);
      const int s = orient3d(p[0], p[1], p[2], lifted);
      const int s_down = orient3d(p[0], p[1], p[2], Point3{p[3][0], p[3][1], std::nextafter(p[3][2], -1e300)});
      BOOST_REQUIRE(s == -s_down); // opposite sides, unless the first three are collinear
    }
}

// orient3d() decides two degenerate kinds itself before CGAL (four points
// in one axis-aligned plane, two equal points): each answers 0, and one
// ulp off the degenerate position the sign is CGAL's, on both sides.
BOOST_AUTO_TEST_CASE(orient3d_shortcuts_decide_only_degenerate_quadruples)
{
  const double z = 0.3;
  const Point3 a{0.1, 0.2, z}, b{1.7, 0.4, z}, c{0.5, 1.9, z};
  const Point3 d{0.9, 0.8, z};
  BOOST_TEST(orient3d(a, b, c, d) == 0);
  for (int k = 0; k < 3; ++k)
    {
      // The same plane perpendicular to each axis in turn.
      auto turn = [k](const Point3 &p) {
        Point3 t;
        t[k] = p[2];
        t[(k + 1) % 3] = p[0];
        t[(k + 2) % 3] = p[1];
        return t;
      };
      BOOST_TEST(orient3d(turn(a), turn(b), turn(c), turn(d)) == 0);
      Point3 up = turn(d), down = turn(d);
      up[k] = std::nextafter(up[k], 2.0);
      down[k] = std::nextafter(down[k], -2.0);
      const int s_up = orient3d(turn(a), turn(b), turn(c), up), s_down = orient3d(turn(a), turn(b), turn(c), down);
      BOOST_TEST(s_up != 0);
      BOOST_TEST(s_up == -s_down);
      BOOST_TEST(s_up == int(CGAL::orientation(exact::to_cgal(turn(a)), exact::to_cgal(turn(b)),
                                               exact::to_cgal(turn(c)), exact::to_cgal(up))));
    }
  // Two equal points, in every position, among points in general position.
  const Point3 p{0.1, 0.2, 0.3}, q{1.1, -0.4, 0.7}, r{-0.3, 0.9, 1.3};
  const std::array<std::array<Point3, 4>, 6> equal{{{p, p, q, r}, {p, q, p, r}, {p, q, r, p},
                                                     {q, p, p, r}, {q, p, r, p}, {q, r, p, p}}};
  for (const auto &e : equal)
    BOOST_TEST(orient3d(e[0], e[1], e[2], e[3]) == 0);
  Point3 near = p;
  near[0] = std::nextafter(near[0], 1.0);
  BOOST_TEST(orient3d(p, q, r, near) != 0);
  BOOST_TEST(orient3d(p, q, r, near) == -orient3d(q, p, r, near));
}

BOOST_AUTO_TEST_CASE(insphere_matches_exact_integer_determinant)
{
  std::mt19937 g(3);
  int zeros = 0;
  for (int trial = 0; trial < 100000; ++trial)
    {
      const int n = trial % 2 ? 4 : 1024;
      const Point3 a = random_grid_point(g, n), b = random_grid_point(g, n), c = random_grid_point(g, n),
                   d = random_grid_point(g, n), e = random_grid_point(g, n);
      const int expected = insphere_reference(a, b, c, d, e, false); // D flips with orientation too
      zeros += expected == 0 && orient_exact(a, b, c, d) != 0;
      BOOST_REQUIRE_EQUAL(insphere(a, b, c, d, e), expected);
    }
  BOOST_TEST(zeros > 100);
}

BOOST_AUTO_TEST_CASE(perturbed_insphere_is_the_limit_of_a_lifting_perturbation)
{
  // For a positive tet and a fifth distinct point, insphere_perturbed never
  // returns 0 and agrees with the cofactor expansion of the perturbed
  // lifted determinant, computed independently in __int128.
  std::mt19937 g(5);
  int ties = 0;
  for (int trial = 0; trial < 200000; ++trial)
    {
      Point3 a = random_grid_point(g, 3), b = random_grid_point(g, 3), c = random_grid_point(g, 3),
             d = random_grid_point(g, 3), e = random_grid_point(g, 3);
      const int o = sign(orient_exact(a, b, c, d));
      if (o == 0 || e == a || e == b || e == c || e == d)
        continue;
      if (o < 0)
        std::swap(c, d);
      const int s = insphere_perturbed(a, b, c, d, e);
      ties += insphere(a, b, c, d, e) == 0;
      BOOST_REQUIRE(s != 0);
      BOOST_REQUIRE_EQUAL(s, insphere_reference(a, b, c, d, e, true));
      // A geometric predicate: invariant under even permutations of the tet.
      BOOST_REQUIRE_EQUAL(s, insphere_perturbed(b, c, a, d, e));
      BOOST_REQUIRE_EQUAL(s, insphere_perturbed(d, c, b, a, e));
    }
  BOOST_TEST(ties > 1000);
}

BOOST_AUTO_TEST_CASE(collinearity)
{
  BOOST_TEST(collinear(Point3{0, 0, 0}, Point3{1, 1, 1}, Point3{1e9, 1e9, 1e9}));
  BOOST_TEST(!collinear(Point3{0, 0, 0}, Point3{1, 1, 1}, Point3{1, 1, std::nextafter(1.0, 2.0)}));
}

// Coplanar orientation: the side of line a-b in the plane of a, b, c.
BOOST_AUTO_TEST_CASE(coplanar_orientation_sides)
{
  const Point3 a{0, 0, 0}, b{0, 0, 1}, c{1, 0, 0};
  BOOST_TEST(coplanar_orientation(a, b, c, {3, 0, -2}) == 1);
  BOOST_TEST(coplanar_orientation(a, b, c, {-1e-300, 0, 4}) == -1);
  BOOST_TEST(coplanar_orientation(a, b, c, {0, 0, 7}) == 0);
}

// Half-planes round the z axis, given out of order, two at one angle and
// two at exactly 0 and 180 degrees from the first (decided in its plane):
// sorted counterclockwise seen from +z, or clockwise round the reversed axis.
BOOST_AUTO_TEST_CASE(half_planes_ordered_round_an_edge)
{
  const std::vector<Point3> apexes = {{1, 0, 0},  {-1, 0, 5}, {0, 1, 0},  {0, -1, 0},
                                      {1, 1, 3},  {2, 0, 7},  {-1, -1, 0}, {1, -1, 0}};
  const Point3 a{0, 0, 0}, b{0, 0, 1};
  BOOST_TEST(order_around_edge(a, b, apexes) == (std::vector<std::size_t>{0, 5, 4, 2, 1, 6, 3, 7}),
             boost::test_tools::per_element());
  BOOST_TEST(order_around_edge(b, a, apexes) == (std::vector<std::size_t>{0, 5, 7, 3, 6, 1, 2, 4}),
             boost::test_tools::per_element());
  // Starting elsewhere rotates the cycle.
  std::vector<Point3> from_90 = apexes;
  std::swap(from_90[0], from_90[2]);
  BOOST_TEST(order_around_edge(a, b, from_90) == (std::vector<std::size_t>{0, 1, 6, 3, 7, 2, 5, 4}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(regression_cocircular_quad_from_cheese)
{
  // bug-insphere-1: five points of cgal/cheese.off.  Points 0, 1, 3, 4 are
  // coplanar and cocircular, so both spheres below pass through the fifth
  // point (exact value 0, checked with rationals).  CGAL 5.5 built with
  // CGAL_USE_SSE2_MAX answered +1 for both, which broke the Delaunay
  // tetrahedralization of that model.
  const Point3 p[5] = {{0.043749999300000002, 0.0125000002, 0.03125},
                       {0.043719999500000002, 0.0118869999, 0.0312799998},
                       {0.0312799998, 0.0131130004, 0.0312799998},
                       {0.0312799998, 0.0118869999, 0.0312799998},
                       {0.03125, 0.0125000002, 0.03125}};
  BOOST_TEST(orient3d(p[0], p[1], p[3], p[4]) == 0);
  BOOST_TEST(insphere(p[0], p[1], p[2], p[3], p[4]) == 0);
  BOOST_TEST(insphere(p[4], p[1], p[2], p[3], p[0]) == 0);
}

BOOST_AUTO_TEST_CASE(insphere_exact_at_small_dyadic_scales)
{
  // Integer grids scaled by 2^-30 and 2^-40: the signs are those of the
  // integer determinants (scaling by a power of two is exact), so the
  // filters are checked away from unit magnitudes too.
  std::mt19937 g(13);
  for (const double scale : {std::ldexp(1.0, -30), std::ldexp(1.0, -40), std::ldexp(1.0, 20)})
    for (int trial = 0; trial < 50000; ++trial)
      {
        const int n = trial % 2 ? 4 : 1024;
        Point3 q[5];
        for (auto &x : q)
          x = random_grid_point(g, n);
        const int expected = insphere_reference(q[0], q[1], q[2], q[3], q[4], false);
        Point3 s[5];
        for (int i = 0; i < 5; ++i)
          s[i] = {q[i][0] * scale + 1.0 * scale * 4096, q[i][1] * scale, q[i][2] * scale};
        BOOST_REQUIRE_EQUAL(insphere(s[0], s[1], s[2], s[3], s[4]), expected);
      }
}

// The static box filters of the batch Delaunay build (geometry/
// exact_predicates.h): whenever they decide, they agree with the exact
// sign; on exact zeros they never decide.  Integer grids give exact
// references (and many zeros); near-cospherical doubles in a unit box are
// compared with the Epick predicates.
BOOST_AUTO_TEST_CASE(box_filters_decide_only_what_is_certain)
{
  std::mt19937 g(11);
  for (const int n : {4, 1024})
    {
      const double insphere_bound = exact::insphere_box_bound({0, 0, 0}, {n - 1.0, n - 1.0, n - 1.0});
      const double orient_bound = exact::orient_box_bound({0, 0, 0}, {n - 1.0, n - 1.0, n - 1.0});
      BOOST_TEST_REQUIRE(insphere_bound > 0);
      BOOST_TEST_REQUIRE(orient_bound > 0);
      int decided = 0, zeros = 0;
      for (int trial = 0; trial < 100000; ++trial)
        {
          const Point3 a = random_grid_point(g, n), b = random_grid_point(g, n), c = random_grid_point(g, n),
                       d = random_grid_point(g, n), e = random_grid_point(g, n);
          const int expected = insphere_reference(a, b, c, d, e, false);
          const int s = exact::insphere_filtered(insphere_bound, a, b, c, d, e);
          if (s != 2)
            BOOST_REQUIRE_EQUAL(s, expected);
          decided += s != 2;
          zeros += expected == 0;
          const int o = exact::orient3d_filtered(orient_bound, a, b, c, d);
          if (o != 2)
            BOOST_REQUIRE_EQUAL(o, sign(orient_exact(a, b, c, d)));
          if (orient_exact(a, b, c, d) == 0)
            BOOST_REQUIRE_EQUAL(o, 2);
          if (expected == 0)
            BOOST_REQUIRE_EQUAL(s, 2);
        }
      if (n == 4)
        BOOST_TEST(zeros > 100); // exact cospherical cases, all left to the exact predicate
      BOOST_TEST(decided > 50000); // the filter is worth having
    }
  // Points within 1e-15 of the unit sphere around (0.5, 0.5, 0.5), in the box [0, 1]^3.
  const double insphere_bound = exact::insphere_box_bound({0, 0, 0}, {1, 1, 1});
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> jitter(-1e-15, 1e-15);
  auto on_sphere = [&]() {
    double x = normal(g), y = normal(g), z = normal(g);
    const double r = std::sqrt(x * x + y * y + z * z) / 0.5;
    return Point3{0.5 + x / r + jitter(g), 0.5 + y / r + jitter(g), 0.5 + z / r + jitter(g)};
  };
  int undecided = 0;
  for (int trial = 0; trial < 20000; ++trial)
    {
      const Point3 a = on_sphere(), b = on_sphere(), c = on_sphere(), d = on_sphere(), e = on_sphere();
      const int s = exact::insphere_filtered(insphere_bound, a, b, c, d, e);
      if (s != 2)
        BOOST_REQUIRE_EQUAL(s, insphere(a, b, c, d, e));
      undecided += s == 2;
    }
  BOOST_TEST(undecided > 1000); // these are the cases the exact predicate is for
}

// An edge in a triangle's plane keeps the triangle from being a face when it
// meets the open triangle: an end inside, or a proper crossing of a side.
// Along a side, through a corner only, or outside, it does not.  Off the
// plane the test says nothing (segment_passes_through_triangle() does).
BOOST_AUTO_TEST_CASE(coplanar_segments_crossing_a_triangle)
{
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const auto crosses = [&](const Point3 &s, const Point3 &t) {
    const bool one = coplanar_segment_crosses_triangle(s, t, a, b, c);
    BOOST_TEST(one == coplanar_segment_crosses_triangle(t, s, c, b, a)); // either order, either sense
    return one;
  };
  BOOST_TEST(crosses({0.2, 0.2, 0}, {2, 2, 0}));    // an end inside
  BOOST_TEST(crosses({-1, 0.25, 0}, {2, 0.25, 0})); // across two sides
  BOOST_TEST(crosses({0.25, -1, 0}, {0.25, 0.25, 0}));
  BOOST_TEST(!crosses({0, 0, 0}, {1, 0, 0}));      // a side itself
  BOOST_TEST(!crosses({-1, 0, 0}, {2, 0, 0}));     // along a side's line
  BOOST_TEST(!crosses({-1, 1, 0}, {1, -1, 0}));    // through corner a only
  BOOST_TEST(!crosses({2, 2, 0}, {3, 1, 0}));      // outside
  BOOST_TEST(!crosses({0.5, 0.5, 0}, {2, -1, 0})); // on side b-c, past b
  BOOST_TEST(!crosses({0.2, 0.2, 1}, {0.2, 0.2, -1})); // not in the plane
  // passes_through_any() takes both kinds, and a box test first.
  const std::vector<std::array<Point3, 3>> faces{{a, b, c}};
  BOOST_TEST(passes_through_any(faces, {0.2, 0.2, 1}, {0.2, 0.2, -1}));
  BOOST_TEST(passes_through_any(faces, {0.2, 0.2, 0}, {2, 2, 0}));
  BOOST_TEST(!passes_through_any(faces, {0.2, 0.2, 1}, {0.2, 0.2, 0.5}));
  BOOST_TEST(!passes_through_any(faces, {5, 5, 1}, {5, 5, -1}));
  BOOST_TEST(!passes_through_any({}, {0.2, 0.2, 1}, {0.2, 0.2, -1}));
}
