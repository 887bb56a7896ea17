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

#include <boost/test/unit_test.hpp>

#include "test_support.h"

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
