// mesh_surface(): the library's one call.  Bad input comes back as
// structured problems with the ids and coordinates involved, never as an
// exception; a valid surface gives a mesh with every input triangle a
// face, the same for one thread or two; the report carries the version,
// the status and the options; a refinement that would ask for more points
// than allowed is refused before it starts.
#define BOOST_TEST_MODULE mesh_surface
#include <intact/geometry/predicates.h>
#include <intact/mesh_surface.h>

#include "mesh_properties.h"
#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>

using namespace intact;

namespace
{
  /// The box [lo, hi]^3 as 12 outward triangles of tag 4.
  SurfaceMesh
  cube(const double lo = 0, const double hi = 1)
  {
    SurfaceMesh s;
    testing::add_welded_box(s, {lo, lo, lo}, {hi, hi, hi});
    s.tags.assign(s.triangles.size(), 4);
    return s;
  }

  const SurfaceProblem *
  find(const MeshResult &r, const SurfaceProblem::Kind kind)
  {
    const auto it = std::find_if(r.problems.begin(), r.problems.end(),
                                 [kind](const SurfaceProblem &p) { return p.kind == kind; });
    return it == r.problems.end() ? nullptr : &*it;
  }
} // namespace

BOOST_AUTO_TEST_CASE(an_open_surface_names_its_open_edge)
{
  SurfaceMesh s = cube();
  s.triangles.pop_back(); // (3 7 5) leaves edges 3-7, 7-5 and 5-3 open
  s.tags.pop_back();
  const MeshResult r = mesh_surface(s);
  BOOST_TEST(int(r.status) == int(MeshStatus::invalid_input));
  BOOST_TEST(r.mesh.tets.empty());
  const SurfaceProblem *p = find(r, SurfaceProblem::Kind::open_edge);
  BOOST_TEST_REQUIRE(p != nullptr);
  BOOST_TEST_REQUIRE(p->vertices.size() == 2u);
  BOOST_TEST_REQUIRE(p->triangles.size() == 1u);
  const auto &t = s.triangles[p->triangles[0]];
  for (const VertexId v : p->vertices)
    BOOST_TEST((std::find(t.begin(), t.end(), v) != t.end()));
  std::vector<VertexId> open{p->vertices[0], p->vertices[1]};
  std::sort(open.begin(), open.end());
  BOOST_TEST((open == std::vector<VertexId>{3, 7} || open == std::vector<VertexId>{5, 7} ||
              open == std::vector<VertexId>{3, 5}));
  BOOST_TEST(p->points.at(0) == s.points[p->vertices[0]]);
}

BOOST_AUTO_TEST_CASE(crossing_triangles_are_named_with_a_point_of_their_contact)
{
  SurfaceMesh s = cube();
  testing::add_welded_box(s, {0.5, 0.5, 0.5}, {1.5, 1.5, 1.5});
  s.tags.resize(s.triangles.size(), 5);
  const MeshResult r = mesh_surface(s);
  BOOST_TEST(int(r.status) == int(MeshStatus::invalid_input));
  const SurfaceProblem *p = find(r, SurfaceProblem::Kind::self_intersection);
  BOOST_TEST_REQUIRE(p != nullptr);
  BOOST_TEST_REQUIRE(p->triangles.size() == 2u);
  BOOST_TEST_REQUIRE(p->points.size() == 1u);
  // The contact point lies on both triangles (to rounding: it is a construction).
  for (const std::size_t k : p->triangles)
    {
      const auto &t = s.triangles[k];
      const Point3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]], &x = p->points[0];
      const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const Point3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      const double distance = std::abs(n[0] * (x[0] - a[0]) + n[1] * (x[1] - a[1]) + n[2] * (x[2] - a[2])) /
                              std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      BOOST_TEST(distance < 1e-12);
      for (int d = 0; d < 3; ++d)
        BOOST_TEST((x[d] >= std::min({a[d], b[d], c[d]}) - 1e-12 && x[d] <= std::max({a[d], b[d], c[d]}) + 1e-12));
    }
}

BOOST_AUTO_TEST_CASE(coordinates_out_of_range_are_refused_with_the_range)
{
  for (const double scale : {1e60, 1e-60})
    BOOST_TEST_CONTEXT("scale " << scale)
    {
      SurfaceMesh s = cube(0, scale);
      const MeshResult r = mesh_surface(s);
      BOOST_TEST(int(r.status) == int(MeshStatus::invalid_input));
      const SurfaceProblem *p = find(r, SurfaceProblem::Kind::coordinate_range);
      BOOST_TEST_REQUIRE(p != nullptr);
      BOOST_TEST(p->message.find("+-1e50") != std::string::npos);
    }
  const MeshResult inside = mesh_surface(cube(1e49, 2e49));
  BOOST_TEST(int(inside.status) == int(MeshStatus::success));
}

BOOST_AUTO_TEST_CASE(a_hole_point_outside_the_domain_is_an_input_problem)
{
  MeshOptions options;
  options.recovery.holes = {{2, 2, 2}};
  const MeshResult r = mesh_surface(cube(), options);
  BOOST_TEST(int(r.status) == int(MeshStatus::invalid_input));
  const SurfaceProblem *p = find(r, SurfaceProblem::Kind::marker);
  BOOST_TEST_REQUIRE(p != nullptr);
  BOOST_TEST(p->message.find("hole point 0 at (2, 2, 2) lies outside the meshed domain") != std::string::npos);
  BOOST_TEST(p->points.at(0) == (Point3{2, 2, 2}));
}

BOOST_AUTO_TEST_CASE(a_size_asking_for_too_many_points_is_refused_before_refining)
{
  MeshOptions options;
  options.refine = true;
  options.refinement.refinement.size = 1e-3; // about 1.5e9 points in the unit cube
  const MeshResult r = mesh_surface(cube(), options);
  BOOST_TEST(int(r.status) == int(MeshStatus::invalid_input));
  const SurfaceProblem *p = find(r, SurfaceProblem::Kind::refinement_failure);
  BOOST_TEST_REQUIRE(p != nullptr);
  BOOST_TEST(p->message.find("about 1.5e+09 points") != std::string::npos);
  BOOST_TEST(r.report.refinement.refinement.inserted == 0u);
}

BOOST_AUTO_TEST_CASE(a_valid_surface_is_meshed_the_same_with_one_thread_or_two)
{
  // Over 2,048 triangles, so that two threads check beside the Delaunay.
  const SurfaceMesh s = testing::grid_box(14);
  BOOST_TEST_REQUIRE(s.triangles.size() >= 2048u);
  std::vector<double> fractions;
  MeshOptions one;
  one.refine = true;
  one.progress = [&fractions](const std::string &, const double f) { fractions.push_back(f); };
  MeshOptions two = one;
  two.threads = 2;
  const MeshResult a = mesh_surface(s, one), b = mesh_surface(s, two);
  BOOST_TEST_REQUIRE(int(a.status) == int(MeshStatus::success));
  BOOST_TEST_REQUIRE(int(b.status) == int(MeshStatus::success));
  testing::check_recovered_mesh(a.surface, a.mesh, false);
  BOOST_TEST((a.mesh.points == b.mesh.points));
  BOOST_TEST((a.mesh.tets == b.mesh.tets));
  BOOST_TEST((a.mesh.regions == b.mesh.regions));
  BOOST_TEST(!fractions.empty());
  for (const double f : fractions)
    BOOST_TEST((f >= 0 && f <= 1));
  BOOST_TEST(a.report.quality_measured);
  BOOST_TEST(a.report.quality.dihedral_min > 0);
  const std::string json = a.report.to_json(a.status);
  BOOST_TEST(json.find(std::string("\"intact_version\": \"") + version() + "\"") != std::string::npos);
  BOOST_TEST(json.find("\"status\": \"success\"") != std::string::npos);
  BOOST_TEST(json.find("\"refine\": true") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_unused_vertex_outside_is_dropped_and_one_inside_is_meshed)
{
  SurfaceMesh s = cube();
  s.points.push_back({3, 0.5, 0.5});     // 8: outside, dropped
  s.points.push_back({0.5, 0.5, 0.5});   // 9: inside, an interior point
  const MeshResult r = mesh_surface(s);
  BOOST_TEST_REQUIRE(int(r.status) == int(MeshStatus::success));
  BOOST_TEST(r.surface.points.size() == 9u);
  BOOST_TEST((r.surface.points[8] == Point3{0.5, 0.5, 0.5}));
  BOOST_TEST((r.mesh.points[8] == Point3{0.5, 0.5, 0.5}));
  const auto dropped = std::find_if(r.warnings.begin(), r.warnings.end(), [](const SurfaceProblem &p) {
    return p.message.find("outside the surface: dropped") != std::string::npos;
  });
  BOOST_TEST_REQUIRE((dropped != r.warnings.end()));
  BOOST_TEST(dropped->vertices == std::vector<VertexId>{8});
  testing::check_recovered_mesh(r.surface, r.mesh);
}
