/**
 * Relocation of a point inside its star (paper §4): the paper's figures
 * built by hand, locked and degenerate stars, and thousands of random
 * stars with the point moved to a flat or inverted position.  Every
 * position returned is checked with exact predicates.
 */
#define BOOST_TEST_MODULE relocation
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/relocation/relocate_point.h>
#include <intact/relocation/smart_laplacian.h>
#include <intact/relocation/star_angles.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <cmath>
#include <random>

using namespace intact;

namespace
{
  /// Adds the face (a, b, c) oriented so that the interior point @p inside is on its positive side.
  void
  add_face(StarBoundary &star, const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &inside)
  {
    if (orient3d(a, b, c, inside) > 0)
      star.faces.push_back({a, b, c});
    else
      star.faces.push_back({a, c, b});
  }

  /**
   * A star-shaped polyhedron around @p centre (testing::radial_surface,
   * scaled and moved).  Scaling the vertices of a star-shaped surface along
   * their rays keeps the centre in its kernel, so the centre is always a
   * valid position.
   */
  template <typename Radius>
  StarBoundary
  radial_star(unsigned int levels, Radius radius, double scale = 1.0, Point3 centre = {0, 0, 0})
  {
    const SurfaceMesh s = testing::radial_surface(levels, radius);
    auto place = [&](const Point3 &p) {
      return Point3{centre[0] + scale * p[0], centre[1] + scale * p[1], centre[2] + scale * p[2]};
    };
    StarBoundary star;
    for (const auto &t : s.triangles)
      add_face(star, place(s.points[t[0]]), place(s.points[t[1]]), place(s.points[t[2]]), centre);
    return star;
  }

  /**
   * radial_star() with 64 radii between 0.5 and 1.5 drawn from @p g, each
   * direction d taking the one that the hash of d . @p mix picks.
   */
  StarBoundary
  random_star(std::mt19937 &g, const unsigned int levels, const std::array<double, 3> &mix, const double scale = 1.0,
              const Point3 &centre = {0, 0, 0})
  {
    std::uniform_real_distribution<double> u(0.5, 1.5);
    std::vector<double> radii(64);
    for (double &r : radii)
      r = u(g);
    auto radius = [&](const std::array<double, 3> &d) {
      return radii[std::hash<double>{}(d[0] * mix[0] + d[1] * mix[1] + d[2] * mix[2]) % radii.size()];
    };
    return radial_star(levels, radius, scale, centre);
  }

  /// The twisted Schönhardt polyhedron ABCDEF (paper Fig. 11) around its axis.
  StarBoundary
  schonhardt_star(double twist_degrees)
  {
    const double pi = std::acos(-1.0), t = twist_degrees * pi / 180;
    Point3 bottom[3], top[3];
    for (int i = 0; i < 3; ++i)
      {
        const double a = 2 * pi * i / 3;
        bottom[i] = {std::cos(a), std::sin(a), 0};
        top[i] = {std::cos(a + t), std::sin(a + t), 1};
      }
    const Point3 inside{0, 0, 0.5};
    StarBoundary star;
    add_face(star, bottom[0], bottom[1], bottom[2], inside);
    add_face(star, top[0], top[1], top[2], inside);
    for (int i = 0; i < 3; ++i)
      {
        const int j = (i + 1) % 3;
        // Each side quad is split along the diagonal that makes it reflex.
        add_face(star, bottom[i], bottom[j], top[j], inside);
        add_face(star, bottom[i], top[j], top[i], inside);
      }
    return star;
  }

  void
  require_moved_and_valid(const StarBoundary &star, const Relocation &r)
  {
    BOOST_TEST_INFO(r.reason);
    BOOST_REQUIRE((r.status == Relocation::Status::moved));
    BOOST_REQUIRE(is_valid_position(star, r.position));
    BOOST_TEST(r.min_quality > 0);
  }

  /// Fig. 12's point: the vertex centroid is outside, the smart Laplacian
  /// refuses, and the LP (after it) moves @p p to a valid position.
  Relocation
  require_only_the_lp_rescues(const StarBoundary &star, const Point3 &p)
  {
    BOOST_TEST(!is_valid_position(star, star_vertex_centroid(star)));
    BOOST_TEST(!is_valid_position(star, p));
    BOOST_TEST(!smart_laplacian(star, p).has_value());
    FeasibleRegionSolver solver;
    const Relocation r = relocate_point(star, p, solver);
    require_moved_and_valid(star, r);
    BOOST_TEST((r.method == Relocation::Method::linear_programming));
    return r;
  }
} // namespace

BOOST_AUTO_TEST_CASE(fig10_concave_pentagon_region_and_barycentre)
{
  // Kernel of this pentagon: y >= 0, y <= x - 1, x + y <= 3, i.e. the
  // triangle (1, 0), (3, 0), (2, 1), whose barycentre is (2, 1/3).
  const std::vector<Point3> pentagon = {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {2, 1, 0}, {0, 3, 0}};
  FeasibleRegionSolver solver;
  const FeasibleRegion region = solver.solve_polygon(pentagon, true);
  BOOST_REQUIRE((region.status == FeasibleRegion::Status::interior));
  // The clipped polygon may carry a repeated corner; its distinct corners
  // are the three expected ones.
  std::vector<Point3> corners;
  for (const Point3 &v : region.vertices)
    if (std::none_of(corners.begin(), corners.end(), [&](const Point3 &c) {
          return std::hypot(c[0] - v[0], c[1] - v[1]) < 1e-9;
        }))
      corners.push_back(v);
  BOOST_TEST(corners.size() == 3u);
  for (const Point3 &expected : {Point3{1, 0, 0}, Point3{3, 0, 0}, Point3{2, 1, 0}})
    BOOST_TEST(std::any_of(corners.begin(), corners.end(), [&](const Point3 &c) {
      return std::hypot(c[0] - expected[0], c[1] - expected[1]) < 1e-9;
    }));
  const Relocation r = relocate_in_polygon(pentagon, solver, RegionPoint::barycentre);
  BOOST_REQUIRE((r.status == Relocation::Status::moved));
  BOOST_TEST(std::abs(r.position[0] - 2.0) < 1e-9);
  BOOST_TEST(std::abs(r.position[1] - 1.0 / 3.0) < 1e-9);
  // Inradius of the triangle (1,0),(3,0),(2,1): area / semi-perimeter.
  BOOST_TEST(std::abs(r.inradius - 1.0 / (1.0 + std::sqrt(2.0))) < 1e-9);
}

BOOST_AUTO_TEST_CASE(fig11_twisted_schonhardt_star_opens_the_flat_tet)
{
  const StarBoundary star = schonhardt_star(30);
  // P on the bottom face ABC: of its 8 tets, ABCP is flat.  (At this
  // twist the kernel lies above ABC: relocation must lift P off it.)
  const Point3 p{0.1, 0.05, 0.0};
  BOOST_TEST(star.faces.size() == 8u);
  BOOST_TEST(orient3d(star.faces[0][0], star.faces[0][1], star.faces[0][2], p) == 0);
  BOOST_TEST(!is_valid_position(star, p));
  FeasibleRegionSolver solver;
  for (const RegionPoint choice : {RegionPoint::chebyshev_centre, RegionPoint::barycentre, RegionPoint::best_quality})
    {
      RelocationOptions options;
      options.laplacian_first = false;
      options.region_point = choice;
      require_moved_and_valid(star, relocate_point(star, p, solver, options));
    }
  require_moved_and_valid(star, relocate_point(star, p, solver));
}

// Fig. 12 as the paper draws it: six tets PCBA, PECA, PBDA, PDEA, CBEP
// and EBDP around P, the last two flat.  P sits on the edge BE of a ridge
// (the bottom CBE, EBD folds into the polyhedron), so the polyhedron
// ABCDE is concave; the Laplacian moves P to the vertex centroid, below
// the ridge and outside; the LP finds a point Q inside.
BOOST_AUTO_TEST_CASE(fig12_the_papers_six_tets_with_two_flat)
{
  const Point3 A{0, 0, 1.5}, B{0, -1, 0}, C{-1, 0, -1}, D{1, 0, -1}, E{0, 1, 0}, P{0, 0, 0};
  const Point3 inside{0, 0, 0.5};
  StarBoundary star;
  for (const auto &f : {std::array<Point3, 3>{C, B, A}, {E, C, A}, {B, D, A}, {D, E, A}, {C, B, E}, {E, B, D}})
    add_face(star, f[0], f[1], f[2], inside);
  BOOST_TEST_REQUIRE(is_valid_position(star, inside));
  // The paper's tets at P: four positive, CBEP and EBDP flat.
  int positive = 0, flat = 0;
  for (const Triangle3 &f : star.faces)
    {
      const int s = orient3d(f[0], f[1], f[2], P);
      positive += s > 0;
      flat += s == 0;
    }
  BOOST_TEST(positive == 4);
  BOOST_TEST(flat == 2);
  // Laplacian: the centroid of A..E, (0, 0, -0.1), is below the ridge;
  // the LP finds Q well inside, above the ridge z = |x|.
  BOOST_TEST(std::abs(star_vertex_centroid(star)[2] + 0.1) < 1e-12);
  const Relocation r = require_only_the_lp_rescues(star, P);
  BOOST_TEST(r.position[2] > std::abs(r.position[0]));
}

BOOST_AUTO_TEST_CASE(fig12_laplacian_leaves_the_kernel_but_the_lp_does_not)
{
  // A star with a long thin spike: the vertex centroid is pulled into the
  // spike, outside the kernel.
  auto spike = [](const std::array<double, 3> &d) { return d[0] > 0.9 ? 40.0 : 1.0; };
  const StarBoundary star = radial_star(2, spike);
  // P on the plane of a face: flat.
  const Triangle3 &f = star.faces[5];
  const Point3 p{(f[0][0] + f[1][0] + f[2][0]) / 3, (f[0][1] + f[1][1] + f[2][1]) / 3,
                 (f[0][2] + f[1][2] + f[2][2]) / 3};
  require_only_the_lp_rescues(star, p);
}

BOOST_AUTO_TEST_CASE(locked_and_degenerate_stars_are_values)
{
  FeasibleRegionSolver solver;
  // Two faces facing away from each other: no point is above z = 0 and below z = -1.
  StarBoundary locked;
  locked.faces.push_back({Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{0, 1, 0}});   // positive side z > 0
  locked.faces.push_back({Point3{0, 0, -1}, Point3{0, 1, -1}, Point3{1, 0, -1}}); // positive side z < -1
  const Relocation r = relocate_point(locked, {0.2, 0.2, 0}, solver);
  BOOST_TEST((r.status == Relocation::Status::locked));
  BOOST_TEST(r.reason.find("empty") != std::string::npos);

  // The paper's definition: a region that is only a plane is locked too.
  StarBoundary flat;
  flat.faces.push_back({Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{0, 1, 0}});
  flat.faces.push_back({Point3{0, 0, 0}, Point3{0, 1, 0}, Point3{1, 0, 0}});
  BOOST_TEST((relocate_point(flat, {0.2, 0.2, 0}, solver).status == Relocation::Status::locked));

  // A zero-area face makes a tet that is flat wherever the point goes.
  StarBoundary degenerate = schonhardt_star(20);
  degenerate.faces.push_back({Point3{0, 0, 0}, Point3{1, 1, 1}, Point3{2, 2, 2}});
  const Relocation d = relocate_point(degenerate, {0, 0, 0.5}, solver);
  BOOST_TEST((d.status == Relocation::Status::degenerate));
  BOOST_TEST(d.reason.find("face 8") != std::string::npos);

  // Twisted close to 60 degrees, the Schönhardt kernel shrinks to a sliver
  // around the centre: still relocatable, with a small inscribed ball.
  const StarBoundary thin = schonhardt_star(59.5);
  RelocationOptions lp_only;
  lp_only.laplacian_first = false;
  const Relocation t = relocate_point(thin, {0.3, 0, 0}, solver, lp_only);
  require_moved_and_valid(thin, t);
  BOOST_TEST(t.inradius < relocate_point(schonhardt_star(30), {0.3, 0, 0}, solver, lp_only).inradius);
}

BOOST_AUTO_TEST_CASE(coplanar_faces)
{
  // The star of a cube's centre: every square split into two coplanar
  // triangles.  P on one square's plane (two flat tets at once).
  const Point3 inside{0.5, 0.5, 0.5};
  StarBoundary star;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {0.0, 1.0})
      {
        Point3 q[4];
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (int k = 0; k < 4; ++k)
          {
            q[k][axis] = side;
            q[k][u] = (k == 1 || k == 2) ? 1.0 : 0.0;
            q[k][v] = (k >= 2) ? 1.0 : 0.0;
          }
        add_face(star, q[0], q[1], q[2], inside);
        add_face(star, q[0], q[2], q[3], inside);
      }
  BOOST_REQUIRE(star.faces.size() == 12u);
  FeasibleRegionSolver solver;
  const Point3 p{0.3, 0.6, 0.0};
  BOOST_TEST(!is_valid_position(star, p));
  for (const RegionPoint choice : {RegionPoint::chebyshev_centre, RegionPoint::barycentre, RegionPoint::best_quality})
    {
      RelocationOptions options;
      options.laplacian_first = false;
      options.region_point = choice;
      const Relocation r = relocate_point(star, p, solver, options);
      require_moved_and_valid(star, r);
      // The region is the cube itself: inradius 1/2, centre and barycentre at its middle.
      BOOST_TEST(std::abs(r.inradius - 0.5) < 1e-9);
      if (choice != RegionPoint::best_quality)
        for (int k = 0; k < 3; ++k)
          BOOST_TEST(std::abs(r.position[k] - 0.5) < 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(extra_constraints_and_box_are_honoured)
{
  const StarBoundary base = radial_star(1, [](const auto &) { return 1.0; });
  FeasibleRegionSolver solver;
  StarBoundary star = base;
  // Stay above z = 0.3: positive side of this triangle.
  star.constraints.push_back({Point3{0, 0, 0.3}, Point3{1, 0, 0.3}, Point3{0, 1, 0.3}});
  star.box = std::array<Point3, 2>{Point3{-1, -1, -1}, Point3{1, 1, 0.6}};
  RelocationOptions options;
  options.laplacian_first = false;
  const Relocation r = relocate_point(star, {0, 0, 0}, solver, options);
  require_moved_and_valid(star, r);
  BOOST_TEST(r.position[2] > 0.3);
  BOOST_TEST(r.position[2] <= 0.6);
}

BOOST_AUTO_TEST_CASE(thousands_of_random_stars)
{
  std::mt19937 g(2024);
  std::uniform_real_distribution<double> u(0.4, 1.6), c(-5, 5), pick(0, 1);
  FeasibleRegionSolver solver;
  int moved = 0, by_lp = 0;
  for (int trial = 0; trial < 3000; ++trial)
    {
      const unsigned int levels = trial % 3 == 0 ? 2 : 1;
      const double scale = trial % 7 == 0 ? 1e-9 : trial % 7 == 1 ? 1e9 : 1.0;
      std::vector<double> radii(1024);
      for (double &r : radii)
        r = u(g);
      // Radius as a deterministic function of the direction.
      auto radius = [&](const std::array<double, 3> &d) {
        const std::size_t h = std::hash<double>{}(d[0] * 7.1 + d[1] * 3.3 + d[2] * 1.7);
        return radii[h % radii.size()];
      };
      const Point3 centre{c(g) * scale, c(g) * scale, c(g) * scale};
      const StarBoundary star = radial_star(levels, radius, scale, centre);
      BOOST_REQUIRE(is_valid_position(star, centre));
      // Move P onto a face plane (flat) or beyond it (inverted).
      const Triangle3 &f = star.faces[std::size_t(pick(g) * star.faces.size()) % star.faces.size()];
      const double beyond = trial % 2 ? 1.0 : 1.3;
      Point3 p;
      for (int k = 0; k < 3; ++k)
        p[k] = centre[k] + beyond * ((f[0][k] + f[1][k] + f[2][k]) / 3 - centre[k]);
      RelocationOptions options;
      options.region_point = std::array{RegionPoint::chebyshev_centre, RegionPoint::barycentre,
                                        RegionPoint::best_quality}[trial % 3];
      options.laplacian_first = trial % 5 != 0; // every fifth goes straight to the LP
      const Relocation r = relocate_point(star, p, solver, options);
      BOOST_TEST_INFO("trial " << trial << ": " << r.reason);
      BOOST_REQUIRE((r.status == Relocation::Status::moved));
      BOOST_REQUIRE(is_valid_position(star, r.position));
      ++moved;
      by_lp += r.method == Relocation::Method::linear_programming;
    }
  BOOST_TEST(moved == 3000);
  BOOST_TEST(by_lp > 0); // the LP path was exercised, not only the Laplacian
}

BOOST_AUTO_TEST_CASE(laplacian_never_lowers_the_worst_quality_of_a_valid_star)
{
  const StarBoundary star = radial_star(1, [](const auto &d) { return 1.0 + 0.3 * d[2]; });
  const Point3 p{0.1, -0.1, 0.2};
  BOOST_REQUIRE(is_valid_position(star, p));
  if (const auto q = smart_laplacian(star, p))
    {
      BOOST_TEST(is_valid_position(star, *q));
      BOOST_TEST(min_quality(star, *q) >= min_quality(star, p));
    }
}

BOOST_AUTO_TEST_CASE(the_early_outs_of_star_quality_answer_as_the_full_measures)
{
  // min_dihedral_exceeds() and min_quality_down_to() stop at the first tet
  // that settles the question; their answers must be those of comparing
  // min_dihedral() and min_quality() over the whole star.
  std::mt19937 g(11);
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  unsigned int higher = 0, lower = 0, below_floor = 0;
  for (int trial = 0; trial < 500; ++trial)
    {
      const StarBoundary star = random_star(g, 1 + trial % 2, {5.3, 2.9, 1.1});
      const Point3 p{step(g) * 0.3, step(g) * 0.3, step(g) * 0.3};
      const double cosine = min_dihedral_cosine(star, p), degrees = min_dihedral(star, p);
      BOOST_TEST(degrees == dihedral_degrees(cosine));
      for (int k = 0; k < 8; ++k)
        {
          const Point3 q{p[0] + step(g), p[1] + step(g), p[2] + step(g)};
          const bool exceeds = min_dihedral(star, q) > degrees;
          BOOST_TEST(min_dihedral_exceeds(star, q, degrees, cosine) == exceeds);
          (exceeds ? higher : lower) += 1;
          const double floor = min_quality(star, p), full = min_quality(star, q);
          const double early = min_quality_down_to(star, q, floor);
          BOOST_TEST((early < floor) == (full < floor));
          if (!(early < floor))
            BOOST_TEST(early == full);
          below_floor += full < floor;
        }
    }
  // Both answers occur, so the test can fail either way.
  BOOST_TEST(higher > 100u);
  BOOST_TEST(lower > 100u);
  BOOST_TEST(below_floor > 100u);
}

BOOST_AUTO_TEST_CASE(star_angles_answer_bit_for_bit_as_the_star_functions)
{
  // StarAngles keeps each face's fixed part (ApexDihedral) and reorders
  // the faces it tries; climb_vertex() relies on its answers being those
  // of min_dihedral_cosine() and min_dihedral_exceeds(), to the last bit,
  // whatever order the faces have reached.  Tiny and huge stars test the
  // shared differences at both ends of the exponent range.
  std::mt19937 g(23);
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  unsigned int higher = 0, lower = 0, flat = 0;
  for (int trial = 0; trial < 300; ++trial)
    {
      const double scale = trial % 3 == 0 ? 1e-7 : trial % 3 == 1 ? 1e7 : 1.0;
      const StarBoundary star =
        random_star(g, 1 + trial % 2, {4.3, 2.7, 1.3}, scale, Point3{scale, -scale, 0.5 * scale});
      StarAngles angles(star);
      Point3 p{scale * (1 + 0.3 * step(g)), scale * (-1 + 0.3 * step(g)), scale * (0.5 + 0.3 * step(g))};
      for (int k = 0; k < 40; ++k)
        {
          const double cosine = min_dihedral_cosine(star, p), degrees = min_dihedral(star, p);
          BOOST_TEST(angles.cosine(p) == cosine);
          for (const Triangle3 &f : star.faces)
            BOOST_TEST(ApexDihedral(f[0], f[1], f[2]).cosine(p) == min_dihedral_cosine(f[0], f[1], f[2], p));
          const Point3 q{p[0] + scale * step(g), p[1] + scale * step(g), p[2] + scale * step(g)};
          const bool exceeds = min_dihedral_exceeds(star, q, degrees, cosine);
          BOOST_TEST(angles.exceeds(q, degrees, cosine) == exceeds);
          (exceeds ? higher : lower) += 1;
          flat += angles.cosine(q) == 1.0;
          if (exceeds)
            p = q; // a walk, as the searches make, so that the order changes along it
        }
    }
  // Both answers, and flat or inverted positions, occur.
  BOOST_TEST(higher > 100u);
  BOOST_TEST(lower > 100u);
  BOOST_TEST(flat > 100u);
}
