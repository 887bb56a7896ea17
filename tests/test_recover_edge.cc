/**
 * Edge recovery by flips: random segments through a Delaunay mesh, and the
 * missing edges of a bumpy surface.  Recovered edges are constraints, so a
 * later recovery never destroys an earlier one.
 */
#define BOOST_TEST_MODULE recover_edge
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_face_by_flips.h>
#include <intact/recovery/flip_in_plane.h>
#include <intact/recovery/recover_edge_in_plane.h>
#include <intact/geometry/predicates.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <cmath>
#include <random>

using namespace intact;

namespace
{
  bool
  is_edge(TetMesh &mesh, VertexId u, VertexId v)
  {
    std::vector<TetId> star;
    collect_vertex_star(mesh, u, star);
    for (const TetId t : star)
      {
        const auto w = mesh.tet(t);
        if (std::find(w.begin(), w.end(), v) != w.end())
          return true;
      }
    return false;
  }
} // namespace

BOOST_AUTO_TEST_CASE(random_segments)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(500, 17));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(3);
  std::uniform_int_distribution<VertexId> pick(0, 499);
  std::vector<std::pair<VertexId, VertexId>> recovered;
  int stuck = 0, flips = 0;
  for (int trial = 0; trial < 1500; ++trial)
    {
      const VertexId u = pick(g), v = pick(g);
      if (u == v || is_edge(mesh, u, v))
        continue;
      // Short segments: two vertices a few tets apart.
      const Point3 &a = mesh.point(u), &b = mesh.point(v);
      const double length2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
      if (length2 > 0.1)
        continue;
      const EdgeRecovery r = recover_edge_by_flips(mesh, u, v);
      const ValidityReport report = check_validity(mesh, {.convex_hull = true});
      BOOST_TEST_INFO(report.summary());
      BOOST_REQUIRE(report.valid());
      if (r.status == EdgeRecovery::Status::recovered)
        {
          BOOST_REQUIRE(is_edge(mesh, u, v));
          BOOST_TEST(r.n_flips > 0u);
          flips += int(r.n_flips);
          recovered.emplace_back(u, v);
        }
      else
        {
          BOOST_TEST(!r.reason.empty());
          ++stuck;
        }
    }
  BOOST_TEST(recovered.size() > 20u);
  for (const auto &[u, v] : recovered) // constraints survive later recoveries
    BOOST_TEST(is_edge(mesh, u, v));
  BOOST_TEST_MESSAGE("recovered " << recovered.size() << " segments with " << flips << " flips, stuck " << stuck);
}

BOOST_AUTO_TEST_CASE(missing_edges_of_a_bumpy_surface)
{
  const SurfaceMesh s = testing::bumpy_surface(3, 31);
  DelaunayResult d = delaunay_tetrahedralize(s.points);
  const MissingConstraints before = find_missing_constraints(d.mesh, s, true);
  BOOST_TEST_REQUIRE(!before.missing_edges.empty());
  std::size_t recovered = 0;
  for (const auto &e : before.missing_edges)
    recovered += recover_edge_by_flips(d.mesh, e[0], e[1]).status == EdgeRecovery::Status::recovered;
  BOOST_TEST(check_validity(d.mesh, {.convex_hull = true}).valid());
  const MissingConstraints after = find_missing_constraints(d.mesh, s, true);
  // A flip may also bring in other missing edges on the way: at most this many remain.
  BOOST_TEST(after.missing_edges.size() <= before.missing_edges.size() - recovered);
  BOOST_TEST(recovered > 0u);
  BOOST_TEST_MESSAGE("missing edges after Delaunay " << before.missing_edges.size() << ", after flips "
                                                     << after.missing_edges.size());

  // Then the triangles whose edges are all present.
  std::size_t faces_recovered = 0, attempted = 0;
  for (const std::size_t k : after.missing_triangles)
    {
      const auto &t = s.triangles[k];
      const FaceRecovery r = recover_face_by_flips(d.mesh, t[0], t[1], t[2]);
      if (r.status == FaceRecovery::Status::missing_edge)
        continue;
      ++attempted;
      faces_recovered += r.status == FaceRecovery::Status::recovered;
    }
  BOOST_TEST(check_validity(d.mesh, {.convex_hull = true}).valid());
  const MissingConstraints last = find_missing_constraints(d.mesh, s, true);
  BOOST_TEST(last.missing_triangles.size() <= after.missing_triangles.size() - faces_recovered);
  BOOST_TEST(last.missing_edges.size() <= after.missing_edges.size()); // constraints were kept
  BOOST_TEST(faces_recovered > 0u);
  BOOST_TEST_MESSAGE("missing faces after Delaunay " << before.missing_triangles.size() << ", after edge flips "
                                                     << after.missing_triangles.size() << ", after face flips "
                                                     << last.missing_triangles.size() << " (" << attempted
                                                     << " attempted)");
}

namespace
{
  /// A fan of 14 long triangles from rim point 0 of an ellipse (10 by 1)
  /// in the plane z = 0, as CAD planes are triangulated, with @p n_off
  /// random points above and below it, at least 1.5 away: the Delaunay
  /// mesh of all of them.  Nearer points make tets that pierce the plane,
  /// which recover_edge_in_plane() does not always mend (doc/recovery.md).
  TetMesh
  fan_in_a_cloud(const unsigned int n_off, std::vector<std::array<VertexId, 2>> &fan_edges)
  {
    std::vector<Point3> points;
    const unsigned int n_rim = 16;
    for (unsigned int k = 0; k < n_rim; ++k)
      points.push_back({10 * std::cos(2 * M_PI * k / n_rim), std::sin(2 * M_PI * k / n_rim), 0});
    std::mt19937 g(5);
    std::uniform_real_distribution<double> x(-12, 12), y(-3, 3), z(1.5, 4);
    for (unsigned int i = 0; i < n_off; ++i)
      points.push_back({x(g), y(g), (i % 2 ? 1 : -1) * z(g)});
    for (VertexId k = 2; k + 1 < n_rim; ++k)
      fan_edges.push_back({0, k});
    return std::move(delaunay_tetrahedralize(points).mesh);
  }
} // namespace

BOOST_AUTO_TEST_CASE(plane_flips_recover_a_fan_with_interior_points_only)
{
  std::vector<std::array<VertexId, 2>> fan;
  TetMesh paper = fan_in_a_cloud(60, fan);
  unsigned int missing = 0, paper_recovered = 0;
  for (const auto &e : fan)
    if (!is_edge(paper, e[0], e[1]))
      {
        ++missing;
        paper_recovered += recover_edge_in_plane(paper, e[0], e[1]).status == EdgeRecovery::Status::recovered;
      }
  BOOST_TEST_REQUIRE(missing > 0u); // else the fan tests nothing
  BOOST_TEST_MESSAGE("fan edges missing after Delaunay " << missing << ", recovered by the paper's swaps "
                                                         << paper_recovered);
  BOOST_TEST(paper_recovered < missing); // the case needs more than swaps
  // Now with plane flips: every fan edge, with new points off the plane only.
  fan.clear();
  TetMesh mesh = fan_in_a_cloud(60, fan);
  const std::size_t n_before = mesh.n_vertices();
  FeasibleRegionSolver solver;
  const Point3 in_plane = mesh.point(1);
  unsigned int new_points = 0;
  for (const auto &e : fan)
    {
      const EdgeRecovery r = recover_edge_in_plane(mesh, e[0], e[1], 256, &solver, &in_plane);
      BOOST_TEST((r.status == EdgeRecovery::Status::recovered), e[0] << "-" << e[1] << ": " << r.reason);
      new_points += r.new_points;
    }
  BOOST_TEST(new_points > 0u);
  BOOST_TEST(mesh.n_vertices() == n_before + new_points);
  for (const auto &e : fan)
    BOOST_TEST(is_edge(mesh, e[0], e[1]));
  for (VertexId v = static_cast<VertexId>(n_before); v < mesh.n_vertices(); ++v)
    BOOST_TEST(orient3d(mesh.point(0), mesh.point(1), mesh.point(2), mesh.point(v)) != 0);
  const ValidityReport report = check_validity(mesh, {.convex_hull = true});
  BOOST_TEST(report.valid(), report.summary());
  BOOST_TEST_MESSAGE("plane flips: " << new_points << " interior points");
}

BOOST_AUTO_TEST_CASE(a_plane_flip_of_an_octahedron_needs_no_point)
{
  // c-d is the short diagonal of the square c p d q, so Delaunay has it,
  // with a above and b below: the flip to p-q cones each half from them.
  const std::vector<Point3> points = {{-1, 0, 0}, {1, 0, 0}, {0, -2, 0}, {0, 2, 0}, {0, 0, 1.5}, {0, 0, -1.5}};
  TetMesh mesh = std::move(delaunay_tetrahedralize(points).mesh);
  BOOST_TEST_REQUIRE(is_edge(mesh, 0, 1));
  BOOST_TEST_REQUIRE(!is_edge(mesh, 2, 3));
  FeasibleRegionSolver solver;
  // Refused when asked to: nothing changes.
  const PlaneFlip refused =
    flip_in_plane(mesh, 0, 1, points[2], &solver, true, [](VertexId, VertexId) { return false; });
  BOOST_TEST(!refused.done);
  BOOST_TEST(is_edge(mesh, 0, 1));
  const PlaneFlip f = flip_in_plane(mesh, 0, 1, points[2], &solver, true);
  BOOST_TEST_REQUIRE(f.done, f.reason);
  BOOST_TEST(f.new_points == 0u);
  BOOST_TEST(!is_edge(mesh, 0, 1));
  BOOST_TEST(is_edge(mesh, 2, 3));
  const ValidityReport report = check_validity(mesh, {.convex_hull = true});
  BOOST_TEST(report.valid(), report.summary());
  // Back the other way: the square is convex both ways.
  const PlaneFlip back = flip_in_plane(mesh, 2, 3, points[0], &solver, true);
  BOOST_TEST(back.done, back.reason);
  BOOST_TEST(is_edge(mesh, 0, 1));
}
