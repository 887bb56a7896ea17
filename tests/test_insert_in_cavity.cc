// Point insertion into a chosen cavity (optimization/insert_in_cavity.h):
// done exactly when the point sees every boundary face and nothing
// constrained or any vertex would be lost; otherwise the mesh is unchanged.
#define BOOST_TEST_MODULE insert_in_cavity
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/vertex_star.h>
#include <intact/mesh/find_simplex.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/optimization/polish_by_flips.h>
#include <intact/optimization/relocate_in_cavity.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <random>

using namespace intact;

namespace
{
  /// Two tets on the triangle (0,0,0) (1,0,0) (0,1,0), apexes above and below.
  TetMesh
  bipyramid()
  {
    return build_from_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}}, {{0, 1, 2, 3}, {0, 2, 1, 4}});
  }

  std::vector<TetId>
  real_tets(const TetMesh &mesh)
  {
    std::vector<TetId> t;
    for (TetId i = 0; i < mesh.n_tet_slots(); ++i)
      if (!mesh.is_deleted(i) && !mesh.is_ghost(i))
        t.push_back(i);
    return t;
  }

  /// The face of tet 0 shared with tet 1.
  FaceRef
  shared_face(const TetMesh &mesh)
  {
    for (unsigned int f = 0; f < 4; ++f)
      if (tet_of(mesh.neighbor(0, f)) == 1)
        return make_face(0, f);
    return invalid_face;
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_point_that_sees_the_boundary_makes_its_star)
{
  TetMesh mesh = bipyramid();
  const VertexId v = insert_in_cavity(mesh, real_tets(mesh), {0.3, 0.3, 0.1});
  BOOST_TEST_REQUIRE(v == 5u);
  BOOST_TEST(mesh.n_real_tets() == 6u); // one per boundary face
  const ValidityReport r = check_validity(mesh);
  BOOST_TEST(r.valid(), r.summary());
  for (const TetId t : real_tets(mesh))
    BOOST_TEST(mesh.has_vertex(t, v));
}

BOOST_AUTO_TEST_CASE(a_point_that_does_not_see_every_face_changes_nothing)
{
  TetMesh mesh = bipyramid();
  const auto before = real_tets(mesh);
  // Outside the bipyramid, and on the plane of a boundary face.
  for (const Point3 p : {Point3{0.3, 0.3, 2}, Point3{0.3, 0, 0.1}})
    {
      BOOST_TEST(insert_in_cavity(mesh, real_tets(mesh), p) == invalid_vertex);
      BOOST_TEST(mesh.n_vertices() == 5u);
      BOOST_TEST((real_tets(mesh) == before));
      BOOST_TEST(check_validity(mesh).valid());
    }
}

BOOST_AUTO_TEST_CASE(constraints_and_vertices_are_never_lost)
{
  TetMesh mesh = bipyramid();
  set_face_constrained(mesh, shared_face(mesh));
  BOOST_TEST(insert_in_cavity(mesh, real_tets(mesh), {0.3, 0.3, 0.1}) == invalid_vertex);
  // The same bipyramid as three tets around the edge joining the apexes:
  // that edge is inside the cavity, so marking it constrained forbids the
  // insertion, which is allowed without the mark.
  for (const bool mark : {false, true})
    {
      TetMesh ring = build_from_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}},
                                     {{0, 1, 3, 4}, {1, 2, 3, 4}, {2, 0, 3, 4}});
      if (mark)
        for (const TetId t : real_tets(ring))
          ring.set_flags(t, ring.flags(t) | (TetMesh::constrained_edge_0
                                             << local_edge(ring.local_index(t, 3), ring.local_index(t, 4))));
      const VertexId v = insert_in_cavity(ring, real_tets(ring), {0.3, 0.3, 0.1});
      BOOST_TEST((v == invalid_vertex) == mark);
      BOOST_TEST(ring.n_real_tets() == (mark ? 3u : 6u));
      BOOST_TEST(check_validity(ring).valid());
    }
  // Four tets around an interior vertex: the cavity would swallow it.
  TetMesh split = build_from_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}},
                                  {{4, 1, 2, 3}, {0, 4, 2, 3}, {0, 1, 4, 3}, {0, 1, 2, 4}});
  BOOST_TEST(insert_in_cavity(split, real_tets(split), {0.25, 0.25, 0.25}) == invalid_vertex);
  BOOST_TEST(split.n_real_tets() == 4u);
}

BOOST_AUTO_TEST_CASE(a_moved_vertex_takes_the_whole_cavity)
{
  // Four tets around an interior vertex 4 and the tet beyond face 0-1-2:
  // vertex 4 moves into the union of all five and re-links it.
  TetMesh mesh = build_from_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}, {0.3, 0.3, -1}},
                                 {{4, 1, 2, 3}, {0, 4, 2, 3}, {0, 1, 4, 3}, {0, 1, 2, 4}, {0, 2, 1, 5}});
  const auto all = real_tets(mesh);
  BOOST_TEST_REQUIRE(all.size() == 5u);
  const Point3 p{0.25, 0.25, -0.05};
  BOOST_TEST(insert_in_cavity(mesh, all, p, 4) == 4u);
  BOOST_TEST(mesh.n_vertices() == 6u); // no vertex added
  BOOST_TEST((mesh.point(4) == p));
  BOOST_TEST(mesh.n_real_tets() == 6u); // the six faces of the union
  BOOST_TEST(check_validity(mesh).valid(), check_validity(mesh).summary());
  // A vertex on the cavity's boundary cannot be the one moved, nor one
  // whose star leaves the cavity.
  TetMesh other = build_from_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}, {0.3, 0.3, -1}},
                                  {{4, 1, 2, 3}, {0, 4, 2, 3}, {0, 1, 4, 3}, {0, 1, 2, 4}, {0, 2, 1, 5}});
  BOOST_TEST(insert_in_cavity(other, real_tets(other), p, 5) == invalid_vertex);
  BOOST_TEST(insert_in_cavity(other, {0, 1, 2}, p, 4) == invalid_vertex);
  BOOST_TEST(check_validity(other).valid());
}

BOOST_AUTO_TEST_CASE(cone_bound_is_half_the_sharpest_boundary_angle)
{
  // One tet: every edge is on the boundary, and its interior angle there is
  // the tet's own dihedral angle; the bound is half the smallest.
  TetMesh one = build_from_tets({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2, 3}});
  BOOST_TEST(cone_dihedral_bound(one, {0}) == 0.5 * std::acos(1.0 / 3) * 180 / std::acos(-1.0),
             boost::test_tools::tolerance(1e-9));
  // The bipyramid: the shared triangle's edges have the two tets' angles
  // added; every cone over its boundary really stays below the bound.
  TetMesh two = bipyramid();
  const double bound = cone_dihedral_bound(two, {0, 1});
  FeasibleRegionSolver solver;
  const CavityPoint c = best_cavity_point(two, {0, 1}, 0, solver);
  BOOST_REQUIRE(!c.cavity.empty());
  BOOST_TEST(c.min_dihedral <= bound + 1e-9);
  BOOST_TEST(bound < 90.0);
  // With only_if_better, a cavity whose bound is below its worst tet is
  // refused before any LP, and the mesh is untouched.
  const CavityPoint refused = best_cavity_point(one, {0}, 0, solver, 96, true);
  BOOST_TEST(refused.cavity.empty());
}

namespace
{
  /// Every real tet's vertices, in slot order: what "unchanged" compares.
  std::vector<std::array<VertexId, 4>>
  tets_of(const TetMesh &mesh)
  {
    std::vector<std::array<VertexId, 4>> tets;
    for (const TetId t : real_tets(mesh))
      tets.push_back(mesh.tet(t));
    return tets;
  }

  double
  mesh_worst_angle(const TetMesh &mesh)
  {
    double worst = 180;
    for (const TetId t : real_tets(mesh))
      worst = std::min(worst, min_dihedral_angle(mesh.point(mesh.vertex(t, 0)), mesh.point(mesh.vertex(t, 1)),
                                                 mesh.point(mesh.vertex(t, 2)), mesh.point(mesh.vertex(t, 3))));
    return worst;
  }

  /// A random vertex of @p mesh moved @p push of the way to a neighbour, if
  /// it is not on the hull and the mesh stays valid; else invalid_vertex.
  VertexId
  pushed_interior_vertex(TetMesh &mesh, std::mt19937 &g, const double push)
  {
    const VertexId v = g() % mesh.n_vertices();
    std::vector<TetId> star;
    collect_vertex_star(mesh, v, star);
    if (std::any_of(star.begin(), star.end(), [&](TetId t) { return mesh.is_ghost(t); }))
      return invalid_vertex;
    const VertexId w = mesh.vertex(star[0], (mesh.local_index(star[0], v) + 1) % 4);
    const Point3 p = mesh.point(v), q = mesh.point(w);
    mesh.set_point(v, {p[0] + push * (q[0] - p[0]), p[1] + push * (q[1] - p[1]), p[2] + push * (q[2] - p[2])});
    if (check_validity(mesh).valid())
      return v;
    mesh.set_point(v, p);
    return invalid_vertex;
  }

  /// A Delaunay mesh of 200 random points, for the relocation tests.
  struct RandomMesh
  {
    DelaunayResult d = delaunay_tetrahedralize(testing::random_points(200, 21));
    TetMesh &mesh = d.mesh;
    FeasibleRegionSolver solver;
    std::vector<TetId> scratch;
  };
} // namespace

BOOST_FIXTURE_TEST_CASE(a_trapped_vertex_moves_into_its_opened_star_or_nothing_changes, RandomMesh)
{
  // Interior vertices of a random Delaunay mesh pushed almost onto a
  // neighbour, so that their stars hold slivers: relocate_in_cavity()
  // either moves the vertex, keeps the mesh valid and raises the worst
  // angle of what it re-meshed (so the mesh's worst cannot fall below
  // what it was), or changes nothing.
  std::mt19937 g(22);
  int moved = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial)
    {
      const VertexId v = pushed_interior_vertex(mesh, g, 0.9);
      if (v == invalid_vertex)
        continue;
      const auto before = tets_of(mesh);
      const double worst_before = mesh_worst_angle(mesh);
      if (!relocate_in_cavity(mesh, v, solver, scratch))
        {
          ++refused;
          BOOST_REQUIRE((tets_of(mesh) == before));
          continue;
        }
      ++moved;
      const ValidityReport r = check_validity(mesh);
      BOOST_REQUIRE_MESSAGE(r.valid(), r.summary());
      BOOST_REQUIRE(mesh.vertex_tet(v) != invalid_tet);
      BOOST_REQUIRE(mesh_worst_angle(mesh) >= worst_before);
    }
  BOOST_TEST_MESSAGE("moved " << moved << ", refused " << refused);
  BOOST_TEST(moved > 5);
}

namespace
{
  /// The worst dihedral angle of the tets (as vertex lists) in @p a that
  /// are not in @p b or that hold @p v, which moved: what a relocation of
  /// v replaced (a = before) or made (a = after).
  double
  worst_angle_of_changed(const std::vector<std::array<VertexId, 4>> &a, const std::vector<std::array<VertexId, 4>> &b,
                         const VertexId v, const std::vector<Point3> &points)
  {
    const auto sorted = [](std::array<VertexId, 4> t) {
      std::sort(t.begin(), t.end());
      return t;
    };
    std::vector<std::array<VertexId, 4>> in_b;
    for (const auto &t : b)
      in_b.push_back(sorted(t));
    std::sort(in_b.begin(), in_b.end());
    double worst = 180;
    for (const auto &t : a) // as stored: positively oriented
      if (std::find(t.begin(), t.end(), v) != t.end() || !std::binary_search(in_b.begin(), in_b.end(), sorted(t)))
        worst = std::min(worst, min_dihedral_angle(points[t[0]], points[t[1]], points[t[2]], points[t[3]]));
    return worst;
  }
} // namespace

BOOST_FIXTURE_TEST_CASE(a_relocation_with_a_climb_raises_what_it_remeshes_or_changes_nothing, RandomMesh)
{
  // As above, with the climb of the last step (raise_worst_tets()): the
  // vertex is put in the cavity whatever its first cone is worth and then
  // climbs, so a refusal must take back a move as well.  Either every
  // point and tet is as it was, or the new tets' worst angle beats that
  // of the tets they replaced; and the climb must beat the relocation
  // alone on some vertices (it moves some that it refuses, or ends higher).
  std::mt19937 g(23);
  int moved = 0, refused = 0, higher_than_plain = 0;
  for (int trial = 0; trial < 300; ++trial)
    {
      // Some stars as Delaunay made them, where the relocation may refuse.
      const VertexId v = pushed_interior_vertex(mesh, g, trial % 3 == 0 ? 0.0 : 0.9);
      if (v == invalid_vertex)
        continue;
      const auto before = tets_of(mesh);
      const std::vector<Point3> points_before = mesh.points();
      TetMesh plain = mesh;
      const bool plain_moved = relocate_in_cavity(plain, v, solver, scratch);
      if (!relocate_in_cavity(mesh, v, solver, scratch, true))
        {
          ++refused;
          BOOST_REQUIRE((tets_of(mesh) == before));
          BOOST_REQUIRE((mesh.points() == points_before));
          continue;
        }
      ++moved;
      const ValidityReport r = check_validity(mesh);
      BOOST_REQUIRE_MESSAGE(r.valid(), r.summary());
      const auto after = tets_of(mesh);
      const double replaced = worst_angle_of_changed(before, after, v, points_before);
      const double made = worst_angle_of_changed(after, before, v, mesh.points());
      BOOST_REQUIRE_MESSAGE(made > replaced, "vertex " << v << ": " << replaced << " -> " << made << " degrees");
      if (!plain_moved || made > worst_angle_of_changed(tets_of(plain), before, v, plain.points()))
        ++higher_than_plain;
    }
  BOOST_TEST_MESSAGE("moved " << moved << " (" << higher_than_plain << " higher than without the climb), refused "
                              << refused);
  BOOST_TEST(moved > 5);
  BOOST_TEST(higher_than_plain > 0);
  BOOST_TEST(refused > 0); // the rollback is exercised
}

BOOST_AUTO_TEST_CASE(polish_raises_the_mean_gamma_and_keeps_the_worst_angle)
{
  // A random Delaunay mesh has many poor tets that 3-2 and 4-4 flips can
  // improve: the polish sweep must keep the mesh valid, never lower its
  // worst dihedral angle, raise its mean gamma, and keep the constrained
  // edges of a few tets.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(400, 31));
  TetMesh &mesh = d.mesh;
  auto mean_gamma = [&] {
    double sum = 0;
    const std::vector<TetId> tets = real_tets(mesh);
    for (const TetId t : tets)
      sum += gamma_quality(mesh.point(mesh.vertex(t, 0)), mesh.point(mesh.vertex(t, 1)),
                           mesh.point(mesh.vertex(t, 2)), mesh.point(mesh.vertex(t, 3)));
    return sum / tets.size();
  };
  std::vector<std::array<VertexId, 2>> constrained;
  std::vector<TetId> scratch;
  for (const TetId t : real_tets(mesh))
    if (t % 50 == 0)
      {
        const VertexId a = mesh.vertex(t, 0), b = mesh.vertex(t, 1);
        BOOST_REQUIRE(mark_edge_constrained(mesh, a, b, scratch));
        constrained.push_back({a, b});
      }
  const double worst_before = mesh_worst_angle(mesh), mean_before = mean_gamma();
  const std::size_t flips = polish_by_flips(mesh);
  BOOST_TEST_MESSAGE("polish: " << flips << " flips, mean gamma " << mean_before << " -> " << mean_gamma());
  BOOST_TEST(flips > 10u);
  const ValidityReport r = check_validity(mesh);
  BOOST_TEST_REQUIRE(r.valid(), r.summary());
  BOOST_TEST(mesh_worst_angle(mesh) >= worst_before);
  BOOST_TEST(mean_gamma() > mean_before);
  for (const auto &e : constrained)
    BOOST_TEST(find_edge_tet(mesh, e[0], e[1], scratch) != invalid_tet);
}
