// The last step of the optimisation (optimization/raise_worst_tets.h) and
// its vertex search (optimization/climb_vertex.h): every change raises the
// worst dihedral angle of what it touches, so the mesh's worst angle never
// falls; the boundary vertices never move and the mesh stays valid under
// exact predicates.
#define BOOST_TEST_MODULE worst_tets
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/geometry/mesh_quality.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/vertex_star.h>
#include <intact/optimization/climb_after_neighbour.h>
#include <intact/optimization/climb_vertex.h>
#include <intact/optimization/raise_worst_tets.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include <boost/test/unit_test.hpp>

#include "mesh_properties.h"
#include "test_support.h"

#include <algorithm>
#include <random>

using namespace intact;

namespace
{
  /// The 12 outward triangles of the box [0, @p x] x [0, 1] x [0, @p z].
  SurfaceMesh
  box(const double x = 2.0, const double z = 1.5)
  {
    SurfaceMesh s;
    for (int i = 0; i < 8; ++i)
      s.points.push_back({i & 1 ? x : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? z : 0.0});
    s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return s;
  }

  double
  tet_angle(const TetMesh &mesh, const TetId t)
  {
    return min_dihedral_angle(mesh.point(mesh.vertex(t, 0)), mesh.point(mesh.vertex(t, 1)),
                              mesh.point(mesh.vertex(t, 2)), mesh.point(mesh.vertex(t, 3)));
  }

  /// The smallest dihedral angle of the real tets of @p tets (all of them if empty).
  double
  worst_angle(const TetMesh &mesh, const std::vector<TetId> &tets = {})
  {
    double worst = 180;
    if (tets.empty())
      {
        for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
          if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
            worst = std::min(worst, tet_angle(mesh, t));
        return worst;
      }
    for (const TetId t : tets)
      if (!mesh.is_ghost(t))
        worst = std::min(worst, tet_angle(mesh, t));
    return worst;
  }

  /// @p s recovered, refined with @p o, as a domain mesh.
  DomainMesh
  refined_domain(const SurfaceMesh &s, const MeshRefinementOptions &o)
  {
    BoundaryRecovery recovered = recover_boundary(s);
    BOOST_TEST_REQUIRE(recovered.report.success);
    VolumeMesh refined = recovered.mesh;
    refine_mesh(s, refined, o);
    return make_domain_mesh(s, refined);
  }

  /// An octahedron of the unit axes around its centre, vertex 6, at @p centre.
  TetMesh
  octahedron(const Point3 &centre)
  {
    std::vector<Point3> p{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, centre};
    std::vector<std::array<VertexId, 4>> t;
    for (const VertexId x : {0u, 1u})
      for (const VertexId y : {2u, 3u})
        for (const VertexId z : {4u, 5u})
          {
            // Positive: the sign of the permutation follows the octant.
            const bool flip = (x == 1) != (y == 3) != (z == 5);
            t.push_back(flip ? std::array<VertexId, 4>{x, z, y, 6} : std::array<VertexId, 4>{x, y, z, 6});
          }
    return build_from_tets(p, t);
  }
} // namespace

BOOST_AUTO_TEST_CASE(the_octahedrons_centre_is_where_the_climb_goes_and_stays)
{
  // The eight tets of the centre are congruent there, each with angles of
  // 90 and acos(1/sqrt 3) = 54.7356 degrees: no move raises them all.
  std::vector<TetId> scratch;
  TetMesh at_centre = octahedron({0, 0, 0});
  BOOST_TEST_REQUIRE(check_validity(at_centre).valid());
  BOOST_TEST(worst_angle(at_centre) == 54.7356, boost::test_tools::tolerance(1e-5));
  BOOST_TEST(!climb_vertex(at_centre, 6, scratch));
  BOOST_TEST((at_centre.point(6) == Point3{0, 0, 0}));
  // From off the centre it climbs to within a tenth of a degree of it.
  TetMesh off = octahedron({0.2, -0.1, 0.15});
  BOOST_TEST_REQUIRE(check_validity(off).valid());
  const double before = worst_angle(off);
  BOOST_TEST_REQUIRE(climb_vertex(off, 6, scratch));
  const ValidityReport r = check_validity(off);
  BOOST_TEST_REQUIRE(r.valid(), r.summary());
  BOOST_TEST_MESSAGE("octahedron: " << before << " -> " << worst_angle(off) << " degrees");
  BOOST_TEST(worst_angle(off) > 54.63);
  for (VertexId v = 0; v < 6; ++v)
    BOOST_TEST(std::abs(off.point(v)[0]) + std::abs(off.point(v)[1]) + std::abs(off.point(v)[2]) == 1.0);
}

BOOST_AUTO_TEST_CASE(a_climb_raises_its_star_and_keeps_every_tet_positive)
{
  // Interior vertices of a random Delaunay mesh pushed most of the way to
  // a neighbour: a climb moves the vertex, keeps the mesh valid (exact
  // orient3d) and raises its star's worst angle, or changes nothing.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(200, 41));
  TetMesh &mesh = d.mesh;
  std::vector<TetId> star, scratch;
  std::mt19937 g(42);
  int moved = 0;
  for (int trial = 0; trial < 200; ++trial)
    {
      const VertexId v = g() % mesh.n_vertices();
      star.clear();
      collect_vertex_star(mesh, v, star);
      const bool on_hull = std::any_of(star.begin(), star.end(), [&](TetId t) { return mesh.is_ghost(t); });
      if (!on_hull)
        {
          const VertexId w = mesh.vertex(star[0], (mesh.local_index(star[0], v) + 1) % 4);
          const Point3 p = mesh.point(v), q = mesh.point(w);
          mesh.set_point(v, {p[0] + 0.8 * (q[0] - p[0]), p[1] + 0.8 * (q[1] - p[1]), p[2] + 0.8 * (q[2] - p[2])});
          if (!check_validity(mesh).valid())
            mesh.set_point(v, p);
        }
      const Point3 start = mesh.point(v);
      const double before = worst_angle(mesh, star);
      if (!climb_vertex(mesh, v, scratch))
        {
          BOOST_REQUIRE((mesh.point(v) == start));
          continue;
        }
      BOOST_REQUIRE(!on_hull); // a hull vertex never moves
      ++moved;
      const ValidityReport r = check_validity(mesh);
      BOOST_REQUIRE_MESSAGE(r.valid(), r.summary());
      BOOST_REQUIRE(worst_angle(mesh, star) > before);
    }
  BOOST_TEST_MESSAGE("moved " << moved << " of 200");
  BOOST_TEST(moved > 20);
}

BOOST_AUTO_TEST_CASE(the_worst_tets_rise_and_the_boundary_stays)
{
  // A refined box whose free vertices are pushed towards neighbours; the
  // step must raise the mesh's worst angle, never move an input vertex,
  // keep every input triangle a face, and report the worst angle as it is.
  const SurfaceMesh s = box();
  MeshRefinementOptions o;
  o.refinement.size = 0.3;
  o.optimization.rounds = 0;
  o.optimization.extra_rounds = 0;
  o.optimization.worst_tet_changes = 0;
  o.optimization.polish = false;
  DomainMesh domain = refined_domain(s, o);
  TetMesh &mesh = domain.mesh;
  BOOST_TEST_REQUIRE(mesh.n_vertices() > domain.n_fixed + 20);
  std::mt19937 g(7);
  std::vector<TetId> star;
  for (int k = 0; k < 40; ++k)
    {
      const VertexId v = domain.n_fixed + g() % (mesh.n_vertices() - domain.n_fixed);
      star.clear();
      collect_vertex_star(mesh, v, star);
      const VertexId w = mesh.vertex(star[0], (mesh.local_index(star[0], v) + 1) % 4);
      const Point3 p = mesh.point(v), q = mesh.point(w);
      mesh.set_point(v, {p[0] + 0.7 * (q[0] - p[0]), p[1] + 0.7 * (q[1] - p[1]), p[2] + 0.7 * (q[2] - p[2])});
      if (!check_validity(mesh).valid())
        mesh.set_point(v, p);
    }
  const std::vector<Point3> fixed(s.points);
  const double before = worst_angle(mesh);
  BOOST_TEST_REQUIRE(before < 5.0);
  FeasibleRegionSolver solver;
  const WorstTetsReport r = raise_worst_tets(domain, 20.0, solver);
  BOOST_TEST_MESSAGE("box: " << before << " -> " << r.worst_after << " degrees, " << r.climbed << " climbs, "
                             << r.flipped << " flips, " << r.inserted << " insertions");
  BOOST_TEST(r.worst_before == before);
  BOOST_TEST(r.worst_after == std::min(20.0, worst_angle(mesh)));
  BOOST_TEST(r.worst_after > 1.5 * before);
  BOOST_TEST(r.climbed + r.flipped + r.inserted > 0u);
  const ValidityReport valid = check_validity(mesh);
  BOOST_TEST_REQUIRE(valid.valid(), valid.summary());
  for (VertexId v = 0; v < domain.n_fixed; ++v)
    BOOST_TEST((mesh.point(v) == fixed[v]));
  testing::check_recovered_mesh(s, extract_volume_mesh(domain));
}

BOOST_AUTO_TEST_CASE(a_tet_of_four_input_vertices_takes_a_point)
{
  // The cube's own tets have only input vertices: at first nothing can
  // climb, and with a bound above their angles the worst of them takes a
  // point inside (remove_by_insertion()), which raises the worst angle;
  // the point then climbs towards the cube's centre, where the cone's
  // worst angle is 45 degrees.  (In the box of
  // the test above, 2 x 1 x 1.5, it would not: a cone from any point has
  // an angle of at most 26.57 degrees at one of its edges, as its tets do.)
  const SurfaceMesh s = box(1.0, 1.0);
  BoundaryRecovery recovered = recover_boundary(s);
  BOOST_TEST_REQUIRE(recovered.report.success);
  DomainMesh domain = make_domain_mesh(s, recovered.mesh);
  BOOST_TEST_REQUIRE(domain.mesh.n_vertices() == 8u);
  const double before = worst_angle(domain.mesh);
  FeasibleRegionSolver solver;
  const WorstTetsReport r = raise_worst_tets(domain, 60.0, solver);
  BOOST_TEST_MESSAGE("box of 8 vertices: " << before << " -> " << r.worst_after << " degrees, " << r.inserted
                                           << " points, " << r.flipped << " flips");
  BOOST_TEST(r.inserted > 0u);
  BOOST_TEST(r.worst_before == before);
  BOOST_TEST(r.worst_after == std::min(60.0, worst_angle(domain.mesh)));
  BOOST_TEST(r.worst_after > 44.0);
  BOOST_TEST(domain.vertex_size.size() == domain.mesh.n_vertices());
  const ValidityReport valid = check_validity(domain.mesh);
  BOOST_TEST_REQUIRE(valid.valid(), valid.summary());
  testing::check_recovered_mesh(s, extract_volume_mesh(domain));
}

BOOST_AUTO_TEST_CASE(a_vertex_its_neighbours_tets_hold_climbs_after_one_of_them)
{
  // The plate whose faces are 8 x 8 grids of 4:1 rectangles, refined
  // without the last step: among its poorest tets are some whose free
  // vertex cannot climb alone but can after a neighbour.  Each such pair of
  // moves must leave every tet of both stars above the tet's angle, keep
  // the mesh valid and move no input vertex.
  SurfaceMesh plate = testing::grid_box(8);
  for (Point3 &p : plate.points)
    p = {2 * p[0], p[1], 0.5 * p[2]};
  MeshRefinementOptions o;
  o.refinement.radius_edge_bound = 1.4;
  o.optimization.worst_tet_changes = 0;
  o.optimization.polish = false;
  DomainMesh domain = refined_domain(plate, o);
  TetMesh &mesh = domain.mesh;
  const auto poorest_tets = [&mesh] {
    std::vector<std::pair<double, TetId>> poorest;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        poorest.push_back({tet_angle(mesh, t), t});
    std::sort(poorest.begin(), poorest.end());
    poorest.resize(60);
    return poorest;
  };
  // First every free vertex of the poorest tets climbs alone while it can.
  std::vector<TetId> star, changed;
  for (int sweep = 0; sweep < 4; ++sweep)
    for (const auto &entry : poorest_tets())
      for (const VertexId u : mesh.tet(entry.second))
        if (u >= domain.n_fixed)
          while (climb_vertex(mesh, u, changed))
            {
            }
  const auto poorest = poorest_tets();
  unsigned int held = 0, freed = 0;
  for (const auto &[angle, t] : poorest)
    for (const VertexId u : mesh.tet(t))
      {
        if (u < domain.n_fixed)
          continue;
        star.clear();
        collect_vertex_star(mesh, u, star);
        if (worst_angle(mesh, star) < angle)
          continue; // t is not the poorest of u's star
        mesh.begin_journal();
        const bool alone = climb_vertex(mesh, u, changed);
        mesh.rollback();
        if (alone)
          continue;
        ++held;
        const Point3 at = mesh.point(u);
        mesh.begin_journal();
        if (climb_after_neighbour(mesh, u, t, domain.n_fixed, changed))
          {
            ++freed;
            BOOST_TEST(!(mesh.point(u) == at));
            BOOST_TEST(worst_angle(mesh, changed) > angle);
            BOOST_TEST(std::is_sorted(changed.begin(), changed.end()));
            const ValidityReport r = check_validity(mesh);
            BOOST_TEST_REQUIRE(r.valid(), r.summary());
            for (VertexId v = 0; v < domain.n_fixed; ++v)
              BOOST_TEST((mesh.point(v) == plate.points[v]));
          }
        else
          BOOST_TEST((mesh.point(u) == at));
        mesh.rollback();
      }
  BOOST_TEST_MESSAGE("plate: " << held << " free vertices of poor tets held, " << freed << " freed by a neighbour");
  BOOST_TEST(freed > 0u);
  // Where every neighbour is fixed there is nothing to try: the octahedron's
  // centre, off the centre, with the six corners fixed.
  TetMesh off = octahedron({0.2, -0.1, 0.15});
  BOOST_TEST(!climb_after_neighbour(off, 6, 0, 6, changed));
  BOOST_TEST((off.point(6) == Point3{0.2, -0.1, 0.15}));
}
