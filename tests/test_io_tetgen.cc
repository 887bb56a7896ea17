// TetGen's facets: several polygons, facet holes, segments and points
// inside a facet (triangulate_facet), and the .poly reader end to end with
// its hole and region lists, through the recovery.
#define BOOST_TEST_MODULE io_tetgen
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/triangulate_facet.h>
#include <intact/recovery/recover_boundary.h>

#include "mesh_properties.h"

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <set>

using namespace intact;

namespace
{
  using Triangles = std::vector<std::array<VertexId, 3>>;

  /// The outer square [0,4]^2 (ids 0-3, counter-clockwise seen from +z) and
  /// the inner square [1,3]^2 (ids 4-7), at height z.
  std::vector<Point3>
  two_squares(const double z = 0)
  {
    return {{0, 0, z}, {4, 0, z}, {4, 4, z}, {0, 4, z}, {1, 1, z}, {3, 1, z}, {3, 3, z}, {1, 3, z}};
  }

  /// Twice the area of triangle t in the xy-plane, signed (exact for these small integers).
  double
  twice_area(const std::vector<Point3> &p, const std::array<VertexId, 3> &t)
  {
    const Point3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }

  bool
  has_edge(const Triangles &triangles, const VertexId a, const VertexId b)
  {
    for (const auto &t : triangles)
      for (unsigned int i = 0; i < 3; ++i)
        if ((t[i] == a && t[(i + 1) % 3] == b) || (t[i] == b && t[(i + 1) % 3] == a))
          return true;
    return false;
  }

  std::string
  refusal(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &polygons,
          const std::vector<Point3> &holes = {})
  {
    std::string why;
    const auto t = triangulate_facet(points, polygons, holes, why);
    return t ? "triangulated" : why;
  }

  std::string
  write_temp(const std::string &name, const std::string &text)
  {
    const auto path = std::filesystem::temp_directory_path() / ("intact_test_io_tetgen_" + name);
    std::ofstream(path) << text;
    return path.string();
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_hole_point_empties_the_inner_loop)
{
  const auto p = two_squares();
  const std::vector<std::vector<VertexId>> loops = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  std::string why;
  const auto holed = triangulate_facet(p, loops, {{2, 2, 7}}, why); // z of a hole point is projected away
  BOOST_TEST_REQUIRE(holed.has_value(), why);
  // 8 vertices, an annulus: 8 triangles, area 16 - 4, nothing over the hole.
  BOOST_TEST(holed->size() == 8u);
  double area = 0;
  for (const auto &t : *holed)
    {
      BOOST_TEST(twice_area(p, t) > 0); // the outer loop's sense
      area += twice_area(p, t) / 2;
      const double cx = (p[t[0]][0] + p[t[1]][0] + p[t[2]][0]) / 3, cy = (p[t[0]][1] + p[t[1]][1] + p[t[2]][1]) / 3;
      BOOST_TEST(!(cx > 1 && cx < 3 && cy > 1 && cy < 3));
    }
  BOOST_TEST(area == 12.0);
  for (const auto &loop : loops)
    for (std::size_t i = 0; i < 4; ++i)
      BOOST_TEST(has_edge(*holed, loop[i], loop[(i + 1) % 4]));

  // Without a hole point the inner loop is kept: its edges are edges.
  const auto filled = triangulate_facet(p, loops, {}, why);
  BOOST_TEST_REQUIRE(filled.has_value(), why);
  BOOST_TEST(filled->size() == 10u);
  area = 0;
  for (const auto &t : *filled)
    area += twice_area(p, t) / 2;
  BOOST_TEST(area == 16.0);
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_TEST(has_edge(*filled, 4 + i, 4 + (i + 1) % 4));

  // The same triangles whatever the loop order: deterministic output.
  const auto again = triangulate_facet(p, loops, {{2, 2, 0}}, why);
  BOOST_TEST((again == holed));
}

BOOST_AUTO_TEST_CASE(segments_and_points_become_edges_and_vertices)
{
  std::vector<Point3> p = two_squares();
  p.resize(4);
  p.push_back({1, 1, 0});
  p.push_back({3, 2, 0});
  p.push_back({3, 3, 0});
  std::string why;
  const auto t = triangulate_facet(p, {{0, 1, 2, 3}, {4, 5}, {6}}, {}, why);
  BOOST_TEST_REQUIRE(t.has_value(), why);
  // Euler: 7 vertices, 4 on the hull -> 2 * 7 - 2 - 4 triangles.
  BOOST_TEST(t->size() == 8u);
  BOOST_TEST(has_edge(*t, 4, 5));
  std::set<VertexId> used;
  for (const auto &tri : *t)
    used.insert(tri.begin(), tri.end());
  BOOST_TEST(used.size() == 7u);
}

BOOST_AUTO_TEST_CASE(tilted_facet_keeps_the_first_loop_orientation)
{
  // The plane x + z = 4 (exact), seen along y: the squares of two_squares()
  // mapped (u, v) -> (u, v, 4 - u).
  std::vector<Point3> p;
  for (const Point3 &q : two_squares())
    p.push_back({q[0], q[1], 4 - q[0]});
  for (const bool reversed : {false, true})
    {
      std::vector<VertexId> outer = {0, 1, 2, 3};
      if (reversed)
        outer = {3, 2, 1, 0};
      std::string why;
      const auto t = triangulate_facet(p, {outer, {4, 5, 6, 7}}, {{2, 2, 2}}, why);
      BOOST_TEST_REQUIRE(t.has_value(), why);
      BOOST_TEST(t->size() == 8u);
      // Each triangle turns as the outer loop: the same sign of orient3d
      // against a point above the plane (in the direction of (1, 0, 1)).
      const Point3 above{3, 2, 3};
      const int sense = orient3d(p[outer[0]], p[outer[1]], p[outer[2]], above);
      BOOST_TEST(sense != 0);
      for (const auto &tri : *t)
        BOOST_TEST(orient3d(p[tri[0]], p[tri[1]], p[tri[2]], above) == sense);
    }
}

BOOST_AUTO_TEST_CASE(facets_that_would_need_new_vertices_are_refused)
{
  const auto p = two_squares();
  auto contains = [](const std::string &s, const std::string &what) {
    BOOST_TEST_INFO("message: " << s);
    BOOST_TEST(s.find(what) != std::string::npos);
  };
  // Two loops whose edges cross: the crossing would be a new vertex.
  std::vector<Point3> q = p;
  q.push_back({2, 2, 0});
  q.push_back({6, 2, 0});
  q.push_back({6, 6, 0});
  q.push_back({2, 6, 0});
  contains(refusal(q, {{0, 1, 2, 3}, {8, 9, 10, 11}}), "crosses another edge of the facet");
  // A corner in the middle of an edge (a T-junction with the next facet).
  q = p;
  q.resize(4);
  q.push_back({2, 0, 0});
  contains(refusal(q, {{0, 1, 2, 3}, {4}}), "edge 0-1 passes through another vertex of the facet");
  // Hole points on an edge, outside, and a segment in the hole.
  contains(refusal(p, {{0, 1, 2, 3}, {4, 5, 6, 7}}, {{2, 1, 0}}), "hole point 0 at (2, 1, 0) lies on an edge");
  contains(refusal(p, {{0, 1, 2, 3}, {4, 5, 6, 7}}, {{5, 5, 0}}), "hole point 0 at (5, 5, 0) lies outside the facet");
  q = p;
  q.push_back({1.5, 2, 0});
  q.push_back({2.5, 2, 0});
  contains(refusal(q, {{0, 1, 2, 3}, {4, 5, 6, 7}, {8, 9}}, {{2, 1.5, 0}}),
           "vertex 8 is outside the facet or inside one of its holes");
  // Two ids at one place; off the plane; nothing closed; all on a line.
  q = p;
  q.push_back({1, 1, 0});
  contains(refusal(q, {{0, 1, 2, 3}, {4, 5, 6, 7}, {8}}), "vertices 4 and 8 fall on one point");
  q = p;
  q[6][2] = 0.5;
  contains(refusal(q, {{0, 1, 2, 3}, {4, 5, 6, 7}}), "the facet is not planar (vertex ");
  contains(refusal(p, {{0, 1}, {4}}), "no polygon of three or more corners");
  contains(refusal(p, {{0, 1, 2, 3}, {4, 5, 4}}), "polygon 1 repeats a corner");
  contains(refusal(p, {{0, 1, 2, 3}, {5, 5}}), "polygon 1 repeats a corner");
  q = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  contains(refusal(q, {{0, 1, 2}, {3}}), "no area");
}

// A square frame (4 x 4 x 1 with a 2 x 2 hole through it) written as
// TetGen writes it: top and bottom are one facet each, a loop with a hole
// loop and a hole point; a region point names the solid.  Read, recovered,
// checked: every input triangle a face, the volume 16 - 4, region id 7.
BOOST_AUTO_TEST_CASE(poly_frame_with_facet_holes_and_a_region_point)
{
  std::string text = "16 3 0 0\n";
  int id = 1;
  for (const double z : {0.0, 1.0})
    for (const Point3 &q : two_squares(z))
      text += std::to_string(id++) + " " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
              std::to_string(z) + "\n";
  text += "10 1\n"
          "2 1 1\n4 1 4 3 2\n4 5 8 7 6\n1 2 2 0\n"    // bottom, seen from below
          "2 1 2\n4 9 10 11 12\n4 13 14 15 16\n1 2 2 1\n" // top
          "1 0 3\n4 1 2 10 9\n1 0 3\n4 2 3 11 10\n1 0 3\n4 3 4 12 11\n1 0 3\n4 4 1 9 12\n"
          "1 0 4\n4 5 13 14 6\n1 0 4\n4 6 14 15 7\n1 0 4\n4 7 15 16 8\n1 0 4\n4 8 16 13 5\n"
          "0\n"
          "1\n1 0.5 0.5 0.5 7 0\n";
  const SurfaceMesh s = read_surface(write_temp("frame.poly", text));
  BOOST_TEST(s.points.size() == 16u);
  BOOST_TEST(s.triangles.size() == 8u + 8u + 16u);
  BOOST_TEST_REQUIRE(s.regions.size() == 1u);
  BOOST_TEST(s.regions[0].id == 7);
  RecoveryOptions options;
  options.holes = s.holes;
  options.regions = s.regions;
  const BoundaryRecovery r = recover_boundary(s, options);
  BOOST_TEST_REQUIRE(r.report.success);
  BOOST_TEST(r.report.boundary_steiner_points_remaining == 0u);
  testing::check_recovered_mesh(s, r.mesh);
  BOOST_TEST(testing::mesh_volume(r.mesh) == 12.0, boost::test_tools::tolerance(1e-12));
  for (const int region : r.mesh.regions)
    BOOST_TEST_REQUIRE(region == 7);

  // Without its hole point the bottom facet keeps the inner square as two
  // more triangles (TetGen's reading of the same file).
  std::string filled = text;
  const std::string bottom = "2 1 1\n4 1 4 3 2\n4 5 8 7 6\n1 2 2 0\n";
  filled.replace(filled.find(bottom), bottom.size(), "2 0 1\n4 1 4 3 2\n4 5 8 7 6\n");
  const SurfaceMesh f = read_surface(write_temp("filled.poly", filled));
  BOOST_TEST(f.triangles.size() == 10u + 8u + 16u);
}
