/**
 * The worklist of optimize_mesh() (MeshChanges): after a step, exactly the
 * vertices whose neighbourhood changed are marked, so that a later round
 * may skip the others without changing its answers.
 */
#define BOOST_TEST_MODULE mesh_changes
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/vertex_star.h>
#include <intact/geometry/quality.h>
#include <intact/optimization/mesh_changes.h>
#include <intact/optimization/poor_tet_cache.h>
#include <intact/recovery/flip_23.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace intact;

namespace
{
  std::set<VertexId>
  marked(const std::vector<char> &touched)
  {
    std::set<VertexId> s;
    for (VertexId v = 0; v < touched.size(); ++v)
      if (touched[v])
        s.insert(v);
    return s;
  }

  /// The vertices of the real tets around @p v, @p v included.
  std::set<VertexId>
  neighbourhood(TetMesh &mesh, const VertexId v)
  {
    std::vector<TetId> star;
    collect_vertex_star(mesh, v, star);
    std::set<VertexId> s;
    for (const TetId t : star)
      for (const VertexId x : mesh.tet(t))
        if (x != infinite_vertex)
          s.insert(x);
    return s;
  }
  /// Two tets on the face (0, 1, 2), apexes 3 and 4 (and, with @p spare, a
  /// sixth point in no tet), and the face they share as seen from tet 0.
  std::pair<TetMesh, FaceRef>
  bipyramid(const bool spare)
  {
    std::vector<Point3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 2}, {1, 1, -2}};
    if (spare)
      p.push_back({9, 9, 9});
    TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    FaceRef shared = invalid_face;
    for (unsigned int f = 0; f < 4; ++f)
      if (!mesh.is_ghost(tet_of(mesh.neighbor(0, f))))
        shared = make_face(0, f);
    return {std::move(mesh), shared};
  }
} // namespace

BOOST_AUTO_TEST_CASE(nothing_changed_marks_nothing)
{
  TetMesh mesh = delaunay_tetrahedralize(testing::random_points(200, 7)).mesh;
  MeshChanges changes;
  changes.snapshot(mesh);
  std::vector<char> touched;
  changes.mark_touched(mesh, touched);
  BOOST_TEST(touched.size() == mesh.n_vertices());
  BOOST_TEST(marked(touched).empty());
}

BOOST_AUTO_TEST_CASE(a_flip_marks_its_five_vertices)
{
  auto [mesh, shared] = bipyramid(true);
  MeshChanges changes;
  changes.snapshot(mesh);
  BOOST_REQUIRE((flip_23(mesh, shared).status == FlipStatus::done));
  std::vector<char> touched;
  changes.mark_touched(mesh, touched);
  // The ghosts around the bipyramid did not change; vertex 5 is in no tet.
  BOOST_TEST((marked(touched) == std::set<VertexId>{0, 1, 2, 3, 4}));
}

BOOST_AUTO_TEST_CASE(a_move_marks_the_point_and_its_neighbours_only)
{
  TetMesh mesh = delaunay_tetrahedralize(testing::random_points(300, 11)).mesh;
  // An interior vertex (on no ghost), moved by a hair.
  VertexId v = invalid_vertex;
  for (VertexId x = 0; x < mesh.n_vertices() && v == invalid_vertex; ++x)
    {
      std::vector<TetId> star;
      collect_vertex_star(mesh, x, star);
      if (std::none_of(star.begin(), star.end(), [&](TetId t) { return mesh.is_ghost(t); }))
        v = x;
    }
  BOOST_REQUIRE(v != invalid_vertex);
  MeshChanges changes;
  changes.snapshot(mesh);
  Point3 q = mesh.point(v);
  q[0] += 1e-9;
  mesh.set_point(v, q);
  std::vector<char> touched(mesh.n_vertices(), 0);
  touched[0] = v == 0 ? 0 : 1; // marks already set stay set
  changes.mark_touched(mesh, touched);
  std::set<VertexId> expected = neighbourhood(mesh, v);
  if (v != 0)
    expected.insert(0);
  BOOST_TEST((marked(touched) == expected));
}

BOOST_AUTO_TEST_CASE(new_points_and_tets_are_marked)
{
  const std::vector<Point3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 2}};
  TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}});
  MeshChanges changes;
  changes.snapshot(mesh);
  const VertexId fresh = mesh.add_vertex({1, 1, 0.5});
  std::vector<char> touched;
  changes.mark_touched(mesh, touched);
  // A point no tet uses yet is marked by no tet; has_touched_vertex() treats
  // ids past the end as touched.
  BOOST_TEST(touched.size() == 5u);
  BOOST_TEST(marked(touched).empty());
  BOOST_TEST(has_touched_vertex(mesh, 0, std::vector<char>(4, 0)) == false);
  mesh.set_vertex(0, 3, fresh);
  std::vector<char> after;
  changes.mark_touched(mesh, after);
  BOOST_TEST((marked(after) == std::set<VertexId>{0, 1, 2, 3, 4}));
}

BOOST_AUTO_TEST_CASE(changed_slots_are_those_rewritten_or_with_a_moved_point)
{
  auto [mesh, shared] = bipyramid(false);
  MeshChanges changes;
  changes.snapshot(mesh);
  const Flip23Result flipped = flip_23(mesh, shared);
  BOOST_REQUIRE((flipped.status == FlipStatus::done));
  std::vector<char> touched;
  std::vector<TetId> slots;
  changes.mark_touched(mesh, touched, &slots);
  std::set<TetId> expected(flipped.tets.begin(), flipped.tets.end());
  BOOST_TEST((std::set<TetId>(slots.begin(), slots.end()) == expected));
  BOOST_TEST(std::is_sorted(slots.begin(), slots.end()));

  // A move changes the slots of the tets around the point, ghosts included.
  changes.snapshot(mesh);
  mesh.set_point(3, {1, 1, 2.5});
  slots.clear();
  changes.mark_touched(mesh, touched, &slots);
  std::set<TetId> around;
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_deleted(t) && mesh.has_vertex(t, 3))
      around.insert(t);
  BOOST_TEST((std::set<TetId>(slots.begin(), slots.end()) == around));
}

BOOST_AUTO_TEST_CASE(the_poor_tet_cache_answers_as_the_test_and_forgets_on_demand)
{
  TetMesh mesh = delaunay_tetrahedralize(testing::random_points(300, 3)).mesh;
  PoorTetCache cache({20.0, 5.0});
  BOOST_TEST(cache.index_of(20.0) == 0u);
  BOOST_TEST(cache.index_of(5.0) == 1u);
  BOOST_TEST(cache.index_of(10.0) == 2u);
  const double cosines[2] = {std::cos(20.0 * std::acos(-1.0) / 180), std::cos(5.0 * std::acos(-1.0) / 180)};
  std::size_t poor[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) // the second pass reads what the first stored
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        for (unsigned int k = 0; k < 2; ++k)
          {
            const VertexId *v = mesh.vertices(t);
            const bool expected = has_dihedral_below(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]),
                                                     mesh.point(v[3]), cosines[k]);
            BOOST_TEST(cache.below(mesh, t, k) == expected);
            poor[k] += pass == 0 && expected;
            // The remembered cosine is the function's, bit for bit, and
            // asking it does not disturb the answers (nor they it).
            const double c =
              min_dihedral_cosine(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
            BOOST_TEST(cache.min_dihedral_cosine(mesh, t) == c);
          }
  // Random points make both kinds.
  BOOST_TEST(poor[0] > poor[1]);
  BOOST_TEST(poor[1] > 0u);

  // A sliver made good: the cache keeps its old answer until told.
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.001}};
  TetMesh one = build_from_tets(p, {{0, 1, 2, 3}});
  TetId real = 0;
  while (one.is_ghost(real))
    ++real;
  PoorTetCache small({20.0, 5.0});
  BOOST_TEST(small.below(one, real, 0));
  const double sliver_cosine = small.min_dihedral_cosine(one, real);
  BOOST_TEST(sliver_cosine > std::cos(20.0 * std::acos(-1.0) / 180));
  one.set_point(3, {0.3, 0.3, 0.8});
  BOOST_TEST(small.below(one, real, 0));
  BOOST_TEST(small.min_dihedral_cosine(one, real) == sliver_cosine);
  small.forget(real);
  BOOST_TEST(!small.below(one, real, 0));
  BOOST_TEST(small.min_dihedral_cosine(one, real) < std::cos(20.0 * std::acos(-1.0) / 180));
}
