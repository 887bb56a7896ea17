/**
 * Constrained Bowyer–Watson insertion (the paper's §3 "enhanced Delaunay
 * insertion"): Steiner points go into a mesh whose present input triangles
 * and edges are marked, and no mark is ever lost.
 */
#define BOOST_TEST_MODULE constrained_insertion
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/delaunay/insert_point.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/recover_segment.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <random>
#include <set>

using namespace intact;

namespace
{
  /// The constrained faces and edges of a mesh, by vertex sets.
  std::pair<std::set<std::array<VertexId, 3>>, std::set<std::array<VertexId, 2>>>
  constraints_of(const TetMesh &mesh)
  {
    std::set<std::array<VertexId, 3>> faces;
    std::set<std::array<VertexId, 2>> edges;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      {
        if (mesh.is_deleted(t))
          continue;
        for (unsigned int f = 0; f < 4; ++f)
          if (is_face_constrained(mesh, make_face(t, f)))
            {
              const auto &fv = tet_numbering::face_vertex[f];
              std::array<VertexId, 3> k{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
              std::sort(k.begin(), k.end());
              faces.insert(k);
            }
        for (unsigned int e = 0; e < 6; ++e)
          if (is_edge_constrained(mesh, t, e))
            {
              std::array<VertexId, 2> k{mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                        mesh.vertex(t, tet_numbering::edge_vertex[e][1])};
              std::sort(k.begin(), k.end());
              edges.insert(k);
            }
      }
    return {faces, edges};
  }
} // namespace

BOOST_AUTO_TEST_CASE(steiner_points_keep_every_constraint)
{
  const SurfaceMesh s = testing::bumpy_surface(3, 31);
  DelaunayResult d = delaunay_tetrahedralize(s.points);
  TetMesh &mesh = d.mesh;
  const MissingConstraints missing = find_missing_constraints(mesh, s, true);
  const auto [faces, edges] = constraints_of(mesh);
  BOOST_TEST_REQUIRE(faces.size() == s.triangles.size() - missing.missing_triangles.size());

  // Steiner points: midpoints of the missing edges, and random points.
  std::vector<Point3> steiner;
  for (const auto &e : missing.missing_edges)
    {
      const Point3 &a = mesh.point(e[0]), &b = mesh.point(e[1]);
      steiner.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
    }
  std::mt19937 g(32);
  std::uniform_real_distribution<double> box(-0.9, 0.9);
  for (int i = 0; i < 300; ++i)
    steiner.push_back({box(g), box(g), box(g)});

  InsertWorkspace ws;
  ws.respect_constraints = true;
  TetId hint = mesh.vertex_tet(0);
  std::size_t inserted = 0, rejected = 0;
  for (const Point3 &p : steiner)
    {
      const VertexId v = mesh.add_vertex(p);
      const InsertResult r = insert_point(mesh, v, hint, ws);
      if (r.status == InsertResult::Status::inserted)
        {
          ++inserted;
          hint = r.new_tet;
        }
      else
        {
          BOOST_REQUIRE((r.status == InsertResult::Status::rejected));
          ++rejected;
        }
      const ValidityReport report = check_validity(mesh, {.convex_hull = true});
      BOOST_TEST_INFO(report.summary());
      BOOST_REQUIRE(report.valid());
    }
  const auto [faces_after, edges_after] = constraints_of(mesh);
  BOOST_TEST((faces_after == faces));
  BOOST_TEST((edges_after == edges));
  BOOST_TEST(inserted > steiner.size() / 2);
  BOOST_TEST_MESSAGE("inserted " << inserted << ", rejected " << rejected);
  // Every marked face is still a face of the mesh, found by its vertices.
  std::vector<TetId> scratch;
  for (const auto &f : faces)
    BOOST_TEST(find_face(mesh, f[0], f[1], f[2], scratch) != invalid_face);
}

BOOST_AUTO_TEST_CASE(unconstrained_mesh_stays_delaunay)
{
  // With no constraint marked, the constrained insertion is plain Delaunay.
  const auto points = testing::random_points(400, 12);
  DelaunayResult d = delaunay_tetrahedralize(std::vector<Point3>(points.begin(), points.begin() + 200));
  InsertWorkspace ws;
  ws.respect_constraints = true;
  TetId hint = d.mesh.vertex_tet(0);
  for (std::size_t i = 200; i < points.size(); ++i)
    {
      const InsertResult r = insert_point(d.mesh, d.mesh.add_vertex(points[i]), hint, ws);
      BOOST_REQUIRE((r.status == InsertResult::Status::inserted));
      hint = r.new_tet;
    }
  BOOST_TEST(check_validity(d.mesh, {.delaunay = true, .convex_hull = true}).valid());
}

BOOST_AUTO_TEST_CASE(every_missing_edge_of_a_bumpy_surface_is_recovered_with_steiner_points)
{
  const SurfaceMesh s = testing::bumpy_surface(3, 31);
  DelaunayResult d = delaunay_tetrahedralize(s.points);
  TetMesh &mesh = d.mesh;
  const MissingConstraints missing = find_missing_constraints(mesh, s, true);
  const auto before = constraints_of(mesh);
  InsertWorkspace ws;
  std::size_t steiner = 0, max_per_edge = 0;
  std::vector<TetId> scratch;
  for (const auto &e : missing.missing_edges)
    {
      const SegmentRecovery r = recover_segment(mesh, e[0], e[1], ws);
      BOOST_TEST_INFO(r.reason);
      BOOST_REQUIRE(r.recovered);
      BOOST_REQUIRE(r.chain.front() == e[0] && r.chain.back() == e[1]);
      for (std::size_t i = 0; i + 1 < r.chain.size(); ++i)
        BOOST_REQUIRE(find_edge_tet(mesh, r.chain[i], r.chain[i + 1], scratch) != invalid_tet);
      steiner += r.chain.size() - 2;
      max_per_edge = std::max(max_per_edge, r.chain.size() - 2);
    }
  const ValidityReport report = check_validity(mesh, {.convex_hull = true});
  BOOST_TEST_INFO(report.summary());
  BOOST_TEST(report.valid());
  const auto after = constraints_of(mesh);
  for (const auto &f : before.first) // the input triangles present before are still there
    BOOST_TEST(after.first.count(f) == 1u);
  for (const auto &e : before.second)
    BOOST_TEST(after.second.count(e) == 1u);
  BOOST_TEST(steiner > 0u);
  BOOST_TEST_MESSAGE(missing.missing_edges.size() << " missing edges recovered with " << steiner
                                                  << " Steiner points, at most " << max_per_edge << " on one edge");
}
