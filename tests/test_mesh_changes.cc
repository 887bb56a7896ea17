/**
 * The worklist of optimize_mesh() (MeshChanges): after a step, exactly the
 * vertices whose neighbourhood changed are marked, so that a later round
 * may skip the others without changing its answers.
 */
#define BOOST_TEST_MODULE mesh_changes
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/vertex_star.h>
#include <intact/optimization/mesh_changes.h>
#include <intact/recovery/flip_23.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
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
  const std::vector<Point3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 2}, {1, 1, -2}, {9, 9, 9}};
  TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  FaceRef shared = invalid_face;
  for (unsigned int f = 0; f < 4; ++f)
    if (!mesh.is_ghost(tet_of(mesh.neighbor(0, f))))
      shared = make_face(0, f);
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
