/**
 * Edge recovery by flips: random segments through a Delaunay mesh, and the
 * missing edges of a bumpy surface.  Recovered edges are constraints, so a
 * later recovery never destroys an earlier one.
 */
#define BOOST_TEST_MODULE recover_edge
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/build_from_tets.h>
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

namespace
{
  /// Grid points of a structured box's corner (units of a grid cell): c-d
  /// is the wrong diagonal of the face square c p d q (z = 3); below it
  /// the half p r1 r2 q, whose two apexes are kept off by flat tets (d p
  /// r1 r2 lie in the plane x - z = -2, c q r2 r1 in x = 0); above it one
  /// apex e.  With @p behind, two tets behind the plane x - z = -2 make
  /// its edge d-r1 flippable.
  TetMesh
  grid_corner(const bool behind, std::vector<Point3> &points)
  {
    enum : VertexId { c, d, p, q, r1, r2, e, x };
    points = {{0, 2, 3}, {1, 1, 3}, {1, 2, 3}, {0, 1, 3}, {0, 2, 2}, {0, 1, 2}, {0.5, 1.5, 4}, {1.5, 1, 1.2}};
    std::vector<std::array<VertexId, 4>> tets = {{c, d, p, r1}, {c, d, r1, r2}, {c, d, r2, q}, {c, d, q, e},
                                                 {c, d, e, p}};
    if (behind)
      tets.insert(tets.end(), {{d, p, r1, x}, {d, r1, r2, x}});
    return build_from_tets(points, tets);
  }

  std::vector<std::array<VertexId, 4>>
  sorted_tets(const TetMesh &mesh)
  {
    std::vector<std::array<VertexId, 4>> all;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        {
          std::array<VertexId, 4> v = mesh.tet(t);
          std::sort(v.begin(), v.end());
          all.push_back(v);
        }
    std::sort(all.begin(), all.end());
    return all;
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_plane_flip_blocked_by_flat_tets_flips_their_edge_first)
{
  std::vector<Point3> points;
  TetMesh mesh = grid_corner(true, points);
  // The premise: every cone of the lower half has a flat tet.
  BOOST_TEST_REQUIRE(orient3d(points[1], points[2], points[4], points[5]) == 0);
  BOOST_TEST_REQUIRE(orient3d(points[0], points[3], points[5], points[4]) == 0);
  const std::size_t n_points = mesh.n_vertices();
  const PlaneFlip f = flip_in_plane(mesh, 0, 1, points[2], nullptr, false);
  BOOST_TEST_REQUIRE(f.done, f.reason);
  BOOST_TEST(f.new_points == 0u);
  BOOST_TEST(mesh.n_vertices() == n_points);
  BOOST_TEST(!is_edge(mesh, 0, 1));
  BOOST_TEST(is_edge(mesh, 2, 3)); // p-q, the diagonal the grid asked for
  BOOST_TEST(is_edge(mesh, 2, 5)); // p-r2: d-r1 flipped in its plane first
  BOOST_TEST(!is_edge(mesh, 1, 4));
  const ValidityReport report = check_validity(mesh);
  BOOST_TEST(report.valid(), report.summary());
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
      {
        const auto v = mesh.tet(t);
        BOOST_TEST(orient3d(points[v[0]], points[v[1]], points[v[2]], points[v[3]]) > 0);
      }
}

BOOST_AUTO_TEST_CASE(a_plane_flip_that_still_fails_undoes_the_flips_before_it)
{
  // The flip of d-r1 succeeds, then the flip of c-d is refused (accept()
  // says yes only the first time): the mesh must be as it was.
  std::vector<Point3> points;
  TetMesh mesh = grid_corner(true, points);
  const auto before = sorted_tets(mesh);
  unsigned int asked = 0;
  const PlaneFlip f = flip_in_plane(mesh, 0, 1, points[2], nullptr, false, [&](VertexId, VertexId) {
    return ++asked == 1;
  });
  BOOST_TEST(!f.done);
  BOOST_TEST(asked == 2u); // asked again after the flip of d-r1
  BOOST_TEST((sorted_tets(mesh) == before));
  BOOST_TEST(check_validity(mesh).valid());
  // Without the tets behind that plane, d-r1 is on the boundary: nothing frees the half.
  TetMesh open = grid_corner(false, points);
  const auto open_before = sorted_tets(open);
  BOOST_TEST(!flip_in_plane(open, 0, 1, points[2], nullptr, false).done);
  BOOST_TEST((sorted_tets(open) == open_before));
}
