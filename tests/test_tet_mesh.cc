/**
 * The mesh kernel and its checker on small hand-built meshes: the checker
 * must accept what is valid and name what is not.
 */
#define BOOST_TEST_MODULE tet_mesh
#include <intact/base/large_array_allocator.h>
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/renumber_vertices.h>
#include <intact/mesh/vertex_star.h>

#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstdint>

using namespace intact;

namespace
{
  const std::vector<Point3> unit_tet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

  /// Two tets on triangle abc, apexes above and below: a bipyramid.
  std::vector<Point3>
  bipyramid(double apex_height)
  {
    return {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, apex_height}, {1, 1, -apex_height}};
  }

  bool
  mentions(const ValidityReport &r, const std::string &what)
  {
    return std::any_of(r.problems.begin(), r.problems.end(),
                       [&](const std::string &p) { return p.find(what) != std::string::npos; });
  }
} // namespace

BOOST_AUTO_TEST_CASE(numbering_tables_match_the_drawing)
{
  // Vertex f lies on the positive side of face f, for the positive unit tet.
  for (unsigned int f = 0; f < 4; ++f)
    {
      const auto &fv = tet_numbering::face_vertex[f];
      BOOST_TEST(orient3d(unit_tet[fv[0]], unit_tet[fv[1]], unit_tet[fv[2]], unit_tet[f]) == 1);
      BOOST_TEST(std::count(fv, fv + 3, f) == 0);
    }
  for (const auto &e : tet_numbering::edge_vertex)
    BOOST_TEST(e[0] < e[1]);
}

BOOST_AUTO_TEST_CASE(single_tet_is_closed_by_four_ghosts)
{
  const TetMesh mesh = build_from_tets(unit_tet, {{0, 1, 2, 3}});
  const ValidityReport r = check_validity(mesh, {.delaunay = true, .convex_hull = true});
  BOOST_TEST_INFO(r.summary());
  BOOST_TEST(r.valid());
  BOOST_TEST(r.n_real_tets == 1u);
  BOOST_TEST(r.n_ghost_tets == 4u);
  BOOST_TEST(r.n_used_vertices == 4u);
}

BOOST_AUTO_TEST_CASE(negative_tets_are_reoriented_and_flat_ones_rejected)
{
  const TetMesh mesh = build_from_tets(unit_tet, {{0, 2, 1, 3}});
  const auto v = mesh.tet(0);
  BOOST_TEST(orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) == 1);

  const std::vector<Point3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  try
    {
      build_from_tets(flat, {{0, 1, 2, 3}});
      BOOST_FAIL("a flat tet was accepted");
    }
  catch (const InvalidTetListError &e)
    {
      BOOST_TEST(e.tets == std::vector<std::size_t>{0});
      BOOST_TEST(std::string(e.what()).find("flat") != std::string::npos);
    }
  BOOST_CHECK_THROW(build_from_tets(unit_tet, {{0, 1, 2, 7}}), InvalidTetListError);
}

BOOST_AUTO_TEST_CASE(face_shared_by_three_tets_is_named)
{
  const std::vector<Point3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.2, 0.2, 2}};
  try
    {
      build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}});
      BOOST_FAIL("a face in three tets was accepted");
    }
  catch (const InvalidTetListError &e)
    {
      BOOST_TEST(e.tets == (std::vector<std::size_t>{0, 1, 2}));
    }
}

namespace
{
  /// The 6 Kuhn tets of the unit cube at @p o (each has the diagonal from
  /// o to o + (1, 1, 1)), over points welded into @p p.
  void
  add_kuhn_cube(std::vector<Point3> &p, std::vector<std::array<VertexId, 4>> &tets, const Point3 &o)
  {
    int axes[3] = {0, 1, 2};
    do
      {
        Point3 x = o;
        std::array<VertexId, 4> t;
        t[0] = testing::welded_index(p, x);
        for (int k = 0; k < 3; ++k)
          {
            x[axes[k]] += 1;
            t[k + 1] = testing::welded_index(p, x);
          }
        tets.push_back(t);
      }
    while (std::next_permutation(axes, axes + 3));
  }
} // namespace

// Two solids touching along an edge (a CAD assembly): four boundary faces
// on the edge.  Their ghosts are linked across the two exterior wedges, so
// one walk round the edge meets both cubes' tets and the four ghosts, and
// the star of an end of the edge is one piece.
BOOST_AUTO_TEST_CASE(solids_touching_along_an_edge_keep_one_ring)
{
  std::vector<Point3> p;
  std::vector<std::array<VertexId, 4>> tets;
  add_kuhn_cube(p, tets, {0, 0, 0});
  add_kuhn_cube(p, tets, {1, 1, 0});
  BOOST_TEST_REQUIRE(p.size() == 14u);
  TetMesh mesh = build_from_tets(p, tets);
  const ValidityReport r = check_validity(mesh);
  BOOST_TEST_INFO(r.summary());
  BOOST_TEST(r.valid());
  const VertexId a = static_cast<VertexId>(std::find(p.begin(), p.end(), Point3{1, 1, 0}) - p.begin());
  const VertexId b = static_cast<VertexId>(std::find(p.begin(), p.end(), Point3{1, 1, 1}) - p.begin());
  std::size_t real_on_edge = 0;
  TetId start = invalid_tet;
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_ghost(t) && mesh.has_vertex(t, a) && mesh.has_vertex(t, b))
      {
        ++real_on_edge;
        start = t;
      }
  BOOST_TEST_REQUIRE(real_on_edge == 4u); // two Kuhn tets of each cube
  std::vector<TetId> ring;
  walk_edge_ring(mesh, start, a, b, [&](TetId t) {
    ring.push_back(t);
    return ring.size() < 100; // a broken ring would not come back
  });
  const auto ghosts = std::count_if(ring.begin(), ring.end(), [&](TetId t) { return mesh.is_ghost(t); });
  BOOST_TEST(ring.size() == 8u);
  BOOST_TEST(ghosts == 4);
  // Around the ring the cubes alternate with pairs of ghosts: real tets of
  // the two cubes are never next to each other.
  for (std::size_t i = 0; i < ring.size(); ++i)
    {
      const TetId u = ring[i], w = ring[(i + 1) % ring.size()];
      if (!mesh.is_ghost(u) && !mesh.is_ghost(w))
        BOOST_TEST((u < 6) == (w < 6));
    }
  for (const VertexId v : {a, b})
    {
      std::vector<TetId> star;
      collect_vertex_star(mesh, v, star);
      std::size_t expected = 0;
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        expected += mesh.has_vertex(t, v);
      BOOST_TEST(star.size() == expected);
    }
}

// Two tets whose wedges round a shared edge overlap: the faces there do not
// alternate between solid and exterior, and the list is refused by name.
BOOST_AUTO_TEST_CASE(overlapping_wedges_round_an_edge_are_refused)
{
  const std::vector<Point3> p = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {0, 1, 0.5}, {1, 1, 0.5}, {-1, 1, 0.5}};
  try
    {
      build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 4, 5}});
      BOOST_FAIL("overlapping tets were accepted");
    }
  catch (const InvalidTetListError &e)
    {
      BOOST_TEST(e.tets == (std::vector<std::size_t>{0, 1}));
      BOOST_TEST(std::string(e.what()).find("boundary edge 0-1 is shared by 4 boundary faces that do not alternate") !=
                  std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(checker_detects_a_non_delaunay_face_and_a_reflex_hull)
{
  // Apexes close to the base plane: each apex is inside the other tet's
  // circumsphere, so the two-tet bipyramid is not Delaunay, but its hull
  // is convex.
  const auto p = bipyramid(0.1);
  const TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  BOOST_TEST(check_validity(mesh).valid());
  const ValidityReport r = check_validity(mesh, {.delaunay = true, .convex_hull = true});
  BOOST_TEST(!r.valid());
  BOOST_TEST(mentions(r, "not Delaunay"));
  // Its Delaunay tetrahedralization is the three tets around edge 3-4.
  const DelaunayResult d = delaunay_tetrahedralize(p);
  BOOST_TEST(check_validity(d.mesh, {.delaunay = true, .convex_hull = true}).valid());
  BOOST_TEST(d.mesh.n_real_tets() == 3u);

  // Apex far outside the base triangle's prism: the union of the two tets
  // has a reflex hull edge.
  const std::vector<Point3> q = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {6, 6, 1}, {1, 1, -1}};
  const TetMesh reflex = build_from_tets(q, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  BOOST_TEST(check_validity(reflex).valid());
  const ValidityReport h = check_validity(reflex, {.convex_hull = true});
  BOOST_TEST(mentions(h, "hull is not convex"));
}

BOOST_AUTO_TEST_CASE(checker_detects_broken_structure)
{
  const auto p = bipyramid(3.0);
  {
    TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    // Inverting a tet breaks both its orientation and its face matching.
    const VertexId a = mesh.vertex(0, 0), b = mesh.vertex(0, 1);
    mesh.set_vertex(0, 0, b);
    mesh.set_vertex(0, 1, a);
    const ValidityReport r = check_validity(mesh);
    BOOST_TEST(mentions(r, "tet 0 is inverted"));
    BOOST_TEST(mentions(r, "do not match"));
  }
  {
    TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    mesh.set_neighbor(make_face(0, 0), mesh.neighbor(0, 1));
    BOOST_TEST(mentions(check_validity(mesh), "not reciprocated"));
  }
  {
    TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    const VertexId apex = 4;
    TetId other = 0;
    auto contains_apex = [&](TetId t) {
      const auto v = mesh.tet(t);
      return std::count(v.begin(), v.end(), apex) != 0;
    };
    while (contains_apex(other))
      ++other;
    mesh.set_vertex_tet(apex, other);
    BOOST_TEST(mentions(check_validity(mesh), "does not contain it"));
  }
  {
    TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    mesh.delete_tet(1);
    BOOST_TEST(mentions(check_validity(mesh), "borders deleted tet 1"));
  }
}

BOOST_AUTO_TEST_CASE(free_list_reuses_slots)
{
  TetMesh mesh;
  for (const Point3 &p : unit_tet)
    mesh.add_vertex(p);
  const TetId a = mesh.create_tet(0, 1, 2, 3), b = mesh.create_tet(0, 1, 2, 3);
  BOOST_TEST(mesh.n_live_tets() == 2u);
  mesh.delete_tet(a);
  BOOST_TEST(mesh.is_deleted(a));
  BOOST_TEST(mesh.n_live_tets() == 1u);
  const TetId c = mesh.create_tet(3, 2, 1, 0);
  BOOST_TEST(c == a);
  BOOST_TEST(!mesh.is_deleted(c));
  BOOST_TEST(mesh.flags(c) == 0);
  BOOST_TEST(mesh.neighbor(c, 2) == invalid_face);
  BOOST_TEST(mesh.n_tet_slots() == 2u);
  (void)b;
}

BOOST_AUTO_TEST_CASE(vertex_star_and_relabelling)
{
  // A vertex inside a cube of corners: its star is every tet around it.
  std::vector<Point3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  p.push_back({0.5, 0.4, 0.3});
  DelaunayResult d = delaunay_tetrahedralize(p);
  TetMesh &mesh = d.mesh;
  std::vector<TetId> star;
  collect_vertex_star(mesh, 8, star);
  std::size_t expected = 0;
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_deleted(t))
      {
        const auto v = mesh.tet(t);
        expected += std::count(v.begin(), v.end(), VertexId(8));
        BOOST_TEST((mesh.flags(t) & TetMesh::mark_a) == 0); // marks cleared
      }
  BOOST_TEST(star.size() == expected);
  BOOST_TEST(star.size() == 12u); // 6 faces of the cube, 2 triangles each

  // Relabelling to a fresh vertex with the same coordinates.
  const VertexId twin = mesh.add_vertex(p[8]);
  relabel_vertex(mesh, 8, twin);
  BOOST_TEST(mesh.vertex_tet(8) == invalid_tet);
  BOOST_TEST(check_validity(mesh, {.delaunay = true, .convex_hull = true}).valid());
  star.clear();
  collect_vertex_star(mesh, twin, star);
  BOOST_TEST(star.size() == 12u);
}

BOOST_AUTO_TEST_CASE(renumbering_keeps_the_mesh)
{
  const auto p = bipyramid(3.0);
  TetMesh mesh = build_from_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const std::vector<VertexId> reversed = {4, 3, 2, 1, 0};
  renumber_vertices(mesh, reversed);
  BOOST_TEST(check_validity(mesh, {.convex_hull = true}).valid());
  for (VertexId v = 0; v < 5; ++v)
    BOOST_TEST(mesh.point(reversed[v]) == p[v]);
}

BOOST_AUTO_TEST_CASE(memory_accounting)
{
  TetMesh mesh;
  mesh.reserve(10, 1000);
  // 32-byte records and 2-byte flags per slot, by capacity.
  BOOST_TEST(mesh.tet_array_bytes() == 1000u * 34u);
}

// The tet arrays' allocator: arrays of 2 MiB or more start on a 2 MiB
// boundary (where a huge page can back them), smaller ones are ordinary,
// and growing across the threshold keeps every element.
BOOST_AUTO_TEST_CASE(large_arrays_are_aligned_for_huge_pages)
{
  constexpr std::size_t huge_page = std::size_t(2) << 20;
  std::vector<std::uint32_t, LargeArrayAllocator<std::uint32_t>> v;
  for (std::uint32_t i = 0; i < 100; ++i)
    v.push_back(i);
  for (std::uint32_t i = 100; i < 3u << 20; ++i) // 12 MiB: several reallocations past the threshold
    v.push_back(i);
  BOOST_TEST(reinterpret_cast<std::uintptr_t>(v.data()) % huge_page == 0u);
  bool kept = true;
  for (std::uint32_t i = 0; i < v.size(); ++i)
    kept = kept && v[i] == i;
  BOOST_TEST(kept);
  std::vector<double, LargeArrayAllocator<double>> small(1000, 1.5);
  BOOST_TEST(small.back() == 1.5);
  // A mesh whose records pass 2 MiB stays valid.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(20000, 5));
  BOOST_TEST(d.mesh.tet_array_bytes() > huge_page);
  BOOST_TEST(check_validity(d.mesh).valid());
}

BOOST_AUTO_TEST_CASE(two_threads_report_what_one_thread_reports)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(20000, 7));
  TetMesh &mesh = d.mesh;
  const TetId n = mesh.n_tet_slots();
  BOOST_TEST_REQUIRE(n >= 2 * 65536u); // both halves are checked on their own
  ValidityOptions one, two;
  two.threads = 2;
  two.delaunay = one.delaunay = true;
  two.convex_hull = one.convex_hull = true;
  BOOST_TEST(check_validity(mesh, two).valid());
  BOOST_TEST(check_validity(mesh, two).n_real_tets == check_validity(mesh, one).n_real_tets);
  // Invert real tets in both halves: each breaks its orientation and the
  // matching of its faces with its neighbours.
  std::vector<TetId> broken;
  for (TetId t : {TetId(3), TetId(n / 2 - 2), TetId(n / 2 + 5), TetId(n - 9)})
    {
      while (mesh.is_deleted(t) || mesh.is_ghost(t))
        ++t;
      const VertexId a = mesh.vertex(t, 0), b = mesh.vertex(t, 1);
      mesh.set_vertex(t, 0, b);
      mesh.set_vertex(t, 1, a);
      broken.push_back(t);
    }
  for (const std::size_t cap : {std::size_t(3), std::size_t(1000)})
    {
      one.max_reported = two.max_reported = cap;
      const ValidityReport r1 = check_validity(mesh, one), r2 = check_validity(mesh, two);
      BOOST_TEST(!r2.valid());
      BOOST_TEST(r2.n_problems == r1.n_problems);
      BOOST_TEST(r2.problems == r1.problems, boost::test_tools::per_element());
      BOOST_TEST(r2.n_real_tets == r1.n_real_tets);
      BOOST_TEST(r2.n_ghost_tets == r1.n_ghost_tets);
      BOOST_TEST(r2.n_used_vertices == r1.n_used_vertices);
      BOOST_TEST(r2.problems.size() == std::min<std::size_t>(cap, r1.n_problems));
    }
  // The last broken tet, in the upper half, is named.
  two.max_reported = 1000;
  BOOST_TEST(mentions(check_validity(mesh, two), "tet " + std::to_string(broken.back()) + " is inverted"));
}
