// Input validation: every kind of problem is found, named with its ids,
// and several are listed at once.
#define BOOST_TEST_MODULE validate_surface
#include <intact/io/find_self_intersections.h>
#include <intact/io/validate_surface.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace intact;

namespace
{
  SurfaceMesh
  tetrahedron()
  {
    SurfaceMesh s;
    s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    s.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    s.tags.assign(4, 0);
    return s;
  }

  bool
  has(const std::vector<SurfaceProblem> &list, SurfaceProblem::Kind kind, const std::string &text)
  {
    for (const auto &p : list)
      if (p.kind == kind && p.message.find(text) != std::string::npos)
        return true;
    return false;
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_closed_tetrahedron_is_valid)
{
  SurfaceMesh s = tetrahedron();
  const SurfaceValidation v = validate_surface(s);
  BOOST_TEST(v.valid());
  BOOST_TEST(v.warnings.empty());
}

BOOST_AUTO_TEST_CASE(problems_are_named)
{
  using K = SurfaceProblem::Kind;
  SurfaceMesh s = tetrahedron();
  s.triangles.pop_back(); // opens edges 1-2, 2-3, 1-3
  auto v = validate_surface(s);
  BOOST_TEST(v.n_errors == 3u);
  BOOST_TEST(has(v.errors, K::open_edge, "edge 1-2"));

  s = tetrahedron();
  s.triangles.push_back({3, 2, 1}); // the last triangle again, reversed
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::duplicate_triangle, "triangle 4 (3 2 1) repeats triangle 3"));

  s = tetrahedron();
  s.points.push_back({0.5, 0, 0});
  s.triangles.push_back({0, 1, 4}); // collinear corners
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::degenerate_triangle, "triangle 4 (0 1 4) has collinear corners"));

  s = tetrahedron();
  s.triangles[2] = {0, 3, 3};
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::degenerate_triangle, "repeats a corner"));

  s = tetrahedron();
  s.triangles[1] = {0, 1, 9};
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::index_out_of_range, "names vertex 9 of 4"));

  s = tetrahedron();
  s.points[2][1] = std::nan("");
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::non_finite_vertex, "vertex 2"));
}

BOOST_AUTO_TEST_CASE(exact_duplicates_are_merged_with_a_warning)
{
  using K = SurfaceProblem::Kind;
  SurfaceMesh s = tetrahedron();
  s.points.push_back({0, 0, 1}); // vertex 4 repeats vertex 3
  s.triangles[3] = {1, 2, 4};
  s.points.push_back({5, 5, 5}); // vertex 5: on no triangle
  const auto v = validate_surface(s);
  BOOST_TEST(v.valid());
  BOOST_TEST(has(v.warnings, K::duplicate_vertex, "vertex 4 at"));
  BOOST_TEST(has(v.warnings, K::unused_vertex, "vertex 4 at (5"));
  BOOST_TEST(s.points.size() == 5u);
  BOOST_TEST((s.triangles[3] == std::array<VertexId, 3>{1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(self_intersections_are_found_and_touching_is_not)
{
  using K = SurfaceProblem::Kind;
  // Two tetrahedra, the second shifted into the first.
  SurfaceMesh s = tetrahedron();
  const SurfaceMesh t = tetrahedron();
  for (const Point3 &p : t.points)
    s.points.push_back({p[0] + 0.25, p[1] + 0.25, p[2] + 0.25});
  for (const auto &f : t.triangles)
    s.triangles.push_back({f[0] + 4, f[1] + 4, f[2] + 4});
  auto v = validate_surface(s);
  BOOST_TEST(!v.valid());
  BOOST_TEST(has(v.errors, K::self_intersection, "self-intersection: triangle"));

  // Shifted by exactly its size along x, they only touch in a vertex: valid
  // (two shells meeting at a point).
  s = tetrahedron();
  for (const Point3 &p : t.points)
    s.points.push_back({p[0] + 2, p[1], p[2]});
  for (const auto &f : t.triangles)
    s.triangles.push_back({f[0] + 4, f[1] + 4, f[2] + 4});
  v = validate_surface(s);
  BOOST_TEST(v.valid());

  // A fold: a fifth vertex so that two triangles over edge 0-1 overlap in
  // their plane.
  s = tetrahedron();
  s.points.push_back({0.5, 0.2, 0});
  s.triangles.push_back({0, 1, 4});
  v = validate_surface(s);
  BOOST_TEST(has(v.errors, K::self_intersection, "triangle 0 (0 2 1)"));
}

BOOST_AUTO_TEST_CASE(bowtie_vertex_near_duplicates_and_orientation)
{
  using K = SurfaceProblem::Kind;
  // Two tetrahedra touching at vertex 0 only: a non-manifold vertex.
  SurfaceMesh s = tetrahedron();
  s.points.push_back({0, 0, -1});
  s.points.push_back({0, -1, 0});
  s.points.push_back({-1, 0, 0});
  for (const auto &t : std::vector<std::array<VertexId, 3>>{{0, 5, 6}, {0, 4, 5}, {0, 6, 4}, {4, 6, 5}})
    s.triangles.push_back(t);
  auto v = validate_surface(s);
  BOOST_TEST(!v.valid());
  BOOST_TEST(has(v.errors, K::non_manifold_vertex, "non-manifold vertex 0 at (0, 0, 0): 2 separate fans"));

  // Two tetrahedra sharing a face (two regions and an interface): the
  // vertices there have edges of three triangles, and are not flagged.
  SurfaceMesh two = tetrahedron();
  two.points.push_back({1, 1, 1});
  for (const auto &t : std::vector<std::array<VertexId, 3>>{{1, 4, 2}, {1, 3, 4}, {2, 4, 3}})
    two.triangles.push_back(t);
  v = validate_surface(two);
  BOOST_TEST(v.valid(), (v.errors.empty() ? "" : v.errors.front().message));

  // The triangles use vertex 4, 1e-13 from vertex 1 (left unused): a
  // warning, and both are kept.
  SurfaceMesh near = tetrahedron();
  near.points.push_back({1 + 1e-13, 0, 0});
  near.triangles = {{0, 2, 4}, {0, 4, 3}, {0, 3, 2}, {4, 2, 3}};
  v = validate_surface(near);
  BOOST_TEST(v.valid());
  BOOST_TEST(has(v.warnings, K::near_duplicate_vertex, "vertices 1 and 4"));
  BOOST_TEST(near.points.size() == 5u);

  // One triangle turned over: a note, not an error.
  SurfaceMesh turned = tetrahedron();
  std::swap(turned.triangles[3][1], turned.triangles[3][2]);
  v = validate_surface(turned);
  BOOST_TEST(v.valid());
  BOOST_TEST(has(v.warnings, K::inconsistent_orientation, "inconsistent across 3 edge(s)"));
}

BOOST_AUTO_TEST_CASE(crossing_pairs_are_the_same_below_and_above_the_sweep_size)
{
  // Up to 2,048 triangles the boxes are paired by a sweep, above by CGAL's
  // segment tree: the same crossing tetrahedra, alone and among 600
  // disjoint ones (2,408 triangles), must give the same pairs.
  SurfaceMesh s = tetrahedron();
  const SurfaceMesh t = tetrahedron();
  auto add_shifted = [&](const double x, const double y, const double z) {
    const VertexId base = static_cast<VertexId>(s.points.size());
    for (const Point3 &p : t.points)
      s.points.push_back({p[0] + x, p[1] + y, p[2] + z});
    for (const auto &f : t.triangles)
      s.triangles.push_back({f[0] + base, f[1] + base, f[2] + base});
  };
  add_shifted(0.25, 0.25, 0.25);
  std::size_t n_small = 0;
  const auto small = find_self_intersections(s, 1000, n_small);
  BOOST_TEST(n_small > 0u);
  for (int k = 0; k < 600; ++k)
    add_shifted(3.0 + 2.0 * (k % 10), 2.0 * ((k / 10) % 10), 2.0 * (k / 100));
  BOOST_REQUIRE(s.triangles.size() > 2048u);
  std::size_t n_large = 0;
  const auto large = find_self_intersections(s, 1000, n_large);
  BOOST_TEST(n_large == n_small);
  BOOST_REQUIRE(large.size() == small.size());
  for (std::size_t i = 0; i < small.size(); ++i)
    {
      BOOST_TEST(large[i].first == small[i].first);
      BOOST_TEST(large[i].second == small[i].second);
    }
}

BOOST_AUTO_TEST_CASE(prepare_then_check_is_validate_in_two_steps)
{
  // intact-mesh prepares the surface (the part that changes it), then
  // checks the triangles beside the Delaunay: the two lists appended must
  // be validate_surface()'s, also when they pass the cap.
  using K = SurfaceProblem::Kind;
  SurfaceMesh s = tetrahedron();
  for (int i = 0; i < 6; ++i)
    s.points.push_back({0, 0, 1}); // vertices 4-9 repeat vertex 3: six warnings
  for (int i = 0; i < 5; ++i)
    s.points.push_back({9.0 + i, 9, 9}); // five unused vertices: five more
  for (int i = 0; i < 4; ++i)
    s.triangles.push_back({0, 1, 2}); // four copies of triangle 0, reversed: errors, and open edges none
  s.triangles.push_back({0, 3, 4}); // a repeated corner once merged
  for (const std::size_t cap : {std::size_t(3), std::size_t(8), std::size_t(100)})
    {
      SurfaceMesh once = s, twice = s;
      const SurfaceValidation v = validate_surface(once, cap);
      SurfaceValidation w = prepare_surface(twice, cap);
      BOOST_TEST(w.n_warnings == 6u);
      BOOST_TEST(w.valid());
      const SurfaceMesh prepared = twice;
      append_problems(w, check_surface(twice, cap), cap);
      BOOST_TEST((twice.points == prepared.points && twice.triangles == prepared.triangles)); // read only
      BOOST_TEST((once.points == twice.points && once.triangles == twice.triangles));
      BOOST_TEST(w.n_errors == v.n_errors);
      BOOST_TEST(w.n_warnings == v.n_warnings);
      BOOST_TEST_REQUIRE(w.errors.size() == v.errors.size());
      BOOST_TEST_REQUIRE(w.warnings.size() == v.warnings.size());
      for (std::size_t i = 0; i < v.errors.size(); ++i)
        BOOST_TEST(w.errors[i].message == v.errors[i].message);
      for (std::size_t i = 0; i < v.warnings.size(); ++i)
        BOOST_TEST(w.warnings[i].message == v.warnings[i].message);
      BOOST_TEST(v.warnings.size() == std::min<std::size_t>(cap, 11));
      BOOST_TEST(has(v.errors, K::duplicate_triangle, "repeats triangle 0"));
    }
  // Indices out of range: prepare_surface() stops, as validate_surface() does.
  SurfaceMesh bad = tetrahedron();
  bad.triangles[0] = {0, 7, 1};
  const SurfaceValidation p = prepare_surface(bad);
  BOOST_TEST(!p.valid());
  BOOST_TEST(has(p.errors, K::index_out_of_range, "names vertex 7 of 4"));
}
