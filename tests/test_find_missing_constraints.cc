/**
 * Missing input edges and triangles after Delaunay (the paper's Table 2
 * "missing edges/faces after Delaunay"), checked against a brute-force
 * search over all tets, and the marking of the present ones.
 */
#define BOOST_TEST_MODULE find_missing_constraints
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/flip_23.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <cmath>
#include <set>

using namespace intact;

namespace
{
  /// Brute force: which edges and triangles of @p s no tet of @p mesh contains.
  MissingConstraints
  brute_force(const TetMesh &mesh, const SurfaceMesh &s)
  {
    std::vector<std::array<VertexId, 4>> tets;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        tets.push_back(mesh.tet(t));
    auto in = [](const std::array<VertexId, 4> &t, VertexId v) { return std::count(t.begin(), t.end(), v) > 0; };
    MissingConstraints m;
    std::set<std::array<VertexId, 2>> edges;
    for (const auto &tri : s.triangles)
      for (int i = 0; i < 3; ++i)
        edges.insert({std::min(tri[i], tri[(i + 1) % 3]), std::max(tri[i], tri[(i + 1) % 3])});
    for (const auto &e : edges)
      if (std::none_of(tets.begin(), tets.end(), [&](const auto &t) { return in(t, e[0]) && in(t, e[1]); }))
        m.missing_edges.push_back(e);
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      {
        const auto &tri = s.triangles[k];
        if (std::none_of(tets.begin(), tets.end(),
                         [&](const auto &t) { return in(t, tri[0]) && in(t, tri[1]) && in(t, tri[2]); }))
          m.missing_triangles.push_back(k);
      }
    m.n_edges = edges.size();
    m.n_triangles = s.triangles.size();
    return m;
  }

  void
  require_same(const MissingConstraints &a, const MissingConstraints &b)
  {
    BOOST_TEST(a.n_edges == b.n_edges);
    BOOST_TEST(a.n_triangles == b.n_triangles);
    BOOST_TEST(a.missing_edges == b.missing_edges);
    BOOST_TEST(a.missing_triangles == b.missing_triangles);
  }

  SurfaceMesh
  schonhardt_prism(double twist_degrees)
  {
    const double pi = std::acos(-1.0), t = twist_degrees * pi / 180;
    SurfaceMesh s;
    for (int i = 0; i < 3; ++i)
      s.points.push_back({std::cos(2 * pi * i / 3), std::sin(2 * pi * i / 3), 0});
    for (int i = 0; i < 3; ++i)
      s.points.push_back({std::cos(2 * pi * i / 3 + t), std::sin(2 * pi * i / 3 + t), 1});
    s.triangles = {{0, 2, 1}, {3, 4, 5}};
    for (VertexId i = 0; i < 3; ++i)
      {
        const VertexId j = (i + 1) % 3;
        s.triangles.push_back({i, j, VertexId(3 + j)}); // the reflex diagonal i - (3 + j)
        s.triangles.push_back({i, VertexId(3 + j), VertexId(3 + i)});
      }
    s.tags.assign(s.triangles.size(), 0);
    return s;
  }
} // namespace

BOOST_AUTO_TEST_CASE(schonhardt_prism_misses_faces)
{
  // No tetrahedralization of the Schönhardt prism's six vertices has all
  // its faces: the Delaunay one must miss some.
  const SurfaceMesh s = schonhardt_prism(30);
  DelaunayResult d = delaunay_tetrahedralize(s.points);
  const MissingConstraints m = find_missing_constraints(d.mesh, s, false);
  require_same(m, brute_force(d.mesh, s));
  BOOST_TEST(!m.missing_triangles.empty());
  BOOST_TEST(!m.missing_edges.empty());
  BOOST_TEST(m.n_edges == 12u);
}

BOOST_AUTO_TEST_CASE(convex_surface_misses_nothing)
{
  const SurfaceMesh s = testing::radial_surface(3, [](const auto &) { return 1.0; });
  DelaunayResult d = delaunay_tetrahedralize(s.points);
  const MissingConstraints m = find_missing_constraints(d.mesh, s, false);
  BOOST_TEST(m.missing_edges.empty());
  BOOST_TEST(m.missing_triangles.empty());
  BOOST_TEST(m.n_triangles == 512u);
}

BOOST_AUTO_TEST_CASE(non_convex_surfaces_match_brute_force_and_get_marked)
{
  for (unsigned int levels = 2; levels <= 3; ++levels)
    {
      const SurfaceMesh s = testing::bumpy_surface(levels, 31);
      DelaunayResult d = delaunay_tetrahedralize(s.points);
      const MissingConstraints m = find_missing_constraints(d.mesh, s, true);
      require_same(m, brute_force(d.mesh, s));
      BOOST_TEST(!m.missing_triangles.empty()); // a bumpy surface is not all Delaunay
      BOOST_TEST(check_validity(d.mesh).valid());
      // Every present triangle is marked on both sides, and flips refuse it.
      std::size_t marked_sides = 0, refused = 0;
      for (TetId t = 0; t < d.mesh.n_tet_slots(); ++t)
        if (!d.mesh.is_deleted(t))
          for (unsigned int f = 0; f < 4; ++f)
            if (is_face_constrained(d.mesh, make_face(t, f)))
              {
                ++marked_sides;
                refused += flip_23(d.mesh, make_face(t, f)).status == FlipStatus::constrained;
              }
      BOOST_TEST(marked_sides == 2 * (m.n_triangles - m.missing_triangles.size()));
      BOOST_TEST(refused > 0u);
    }
}
