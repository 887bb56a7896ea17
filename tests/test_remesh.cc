// Local remeshing around a moving interface (issue 7): a solid (a hole)
// moves inside a box; every step must keep the interface triangles as
// faces with their exact new coordinates, leave only strictly positive
// tets that fill exactly the fluid's volume, touch only a neighbourhood of
// the solid, and undo itself completely when it cannot succeed.
#define BOOST_TEST_MODULE remesh
#include "test_support.h"

#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>
#include <intact/remesh/moving_mesh.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>

using namespace intact;

namespace
{
  /// A box [-2, 2]^3 (tag 1, each face an 8 x 8 grid of triangle pairs)
  /// around a ball of radius 0.5 (tag 2, a hole).
  SurfaceMesh
  box_with_ball()
  {
    SurfaceMesh s = testing::radial_surface(2, [](const auto &) { return 0.5; });
    for (int &t : s.tags)
      t = 2;
    std::map<Point3, VertexId> index;
    auto vertex = [&](const Point3 &p) {
      auto [it, fresh] = index.emplace(p, static_cast<VertexId>(s.points.size()));
      if (fresh)
        s.points.push_back(p);
      return it->second;
    };
    const int n = 8;
    for (int axis = 0; axis < 3; ++axis)
      for (const double side : {-2.0, 2.0})
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j)
            {
              auto at = [&](int a, int b) {
                Point3 p{};
                p[axis] = side;
                p[(axis + 1) % 3] = -2 + 4.0 * a / n;
                p[(axis + 2) % 3] = -2 + 4.0 * b / n;
                return vertex(p);
              };
              const VertexId a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
              s.triangles.push_back({a, b, c});
              s.triangles.push_back({a, c, d});
              s.tags.push_back(1);
              s.tags.push_back(1);
            }
    return s;
  }

  MovingMesh
  initial_mesh(const SurfaceMesh &s, const bool ball_is_hole = true)
  {
    RecoveryOptions options;
    if (ball_is_hole)
      options.holes = {{0, 0, 0}};
    BoundaryRecovery r = recover_boundary(s, options);
    BOOST_TEST_REQUIRE(r.report.success);
    MeshRefinementOptions refine;
    refine.refinement.size = 0.35;
    refine_mesh(s, r.mesh, refine);
    return MovingMesh(r.mesh, s);
  }

  /// The fluid's volume: the box's (64) less the ball's, from its
  /// consistently oriented triangles.
  double
  enclosed_volume(const SurfaceMesh &s)
  {
    double ball = 0;
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      if (s.tags[k] == 2)
        {
          const auto &t = s.triangles[k];
          ball += signed_volume({0, 0, 0}, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
        }
    return 64 - std::abs(ball);
  }

  /// The properties a step promises, from the arrays alone.
  void
  check_mesh(const MovingMesh &m)
  {
    const VolumeMesh v = m.volume();
    const SurfaceMesh &s = m.surface();
    for (std::size_t i = 0; i < s.points.size(); ++i)
      BOOST_REQUIRE(v.points[i] == s.points[i]); // the interface's exact coordinates
    std::map<FaceKey, int> faces;
    double volume = 0;
    for (const auto &t : v.tets)
      {
        BOOST_REQUIRE_EQUAL(orient3d(v.points[t[0]], v.points[t[1]], v.points[t[2]], v.points[t[3]]), 1);
        for (unsigned int f = 0; f < 4; ++f)
          ++faces[make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4])];
        volume += signed_volume(v.points[t[0]], v.points[t[1]], v.points[t[2]], v.points[t[3]]);
      }
    std::map<FaceKey, int> input;
    for (const auto &t : s.triangles)
      {
        const FaceKey k = make_face_key(t[0], t[1], t[2]);
        ++input[k];
        BOOST_REQUIRE_MESSAGE(faces[k] == 1, "surface triangle " << k[0] << " " << k[1] << " " << k[2]
                                                                  << " is a face of " << faces[k] << " tets");
      }
    for (const auto &[k, n] : faces)
      {
        BOOST_REQUIRE(n <= 2);
        if (n == 1)
          BOOST_REQUIRE(input.count(k)); // no other boundary face: no Steiner point on the surface
      }
    BOOST_CHECK_CLOSE(volume, enclosed_volume(s), 1e-8); // no overlap, no gap
  }

  /// The ball's vertices (tag 2) and their positions after a shift by @p d.
  std::pair<std::vector<VertexId>, std::vector<Point3>>
  shifted_ball(const MovingMesh &m, const Point3 &d)
  {
    std::vector<VertexId> ids;
    std::vector<Point3> to;
    const SurfaceMesh &s = m.surface();
    std::vector<char> seen(s.points.size(), 0);
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      if (s.tags[k] == 2)
        for (const VertexId v : s.triangles[k])
          if (!seen[v]++)
            {
              ids.push_back(v);
              to.push_back({s.points[v][0] + d[0], s.points[v][1] + d[1], s.points[v][2] + d[2]});
            }
    return {ids, to};
  }
} // namespace

BOOST_AUTO_TEST_CASE(the_mesh_is_taken_as_it_is)
{
  const MovingMesh m = initial_mesh(box_with_ball());
  check_mesh(m);
}

BOOST_AUTO_TEST_CASE(a_ball_moving_further_than_an_element_keeps_its_faces)
{
  MovingMesh m = initial_mesh(box_with_ball());
  const std::size_t n = m.n_tets();
  // 0.4 per step: more than the ball's own edges (about 0.3), so the
  // first layer of tets would invert without remeshing.
  std::size_t spoilt = 0;
  for (int step = 0; step < 6; ++step)
    {
      // Back and forth: x goes 0.3, 0.6, 0.3, 0, -0.3, 0 and stays 0.9 from the wall.
      const double dx = step < 2 || step == 5 ? 0.3 : -0.3;
      const auto [ids, to] = shifted_ball(m, {dx, 0.15 * (step % 2 ? -1 : 1), 0.05});
      RemeshOptions options;
      const RemeshReport r = m.move(ids, to, options);
      BOOST_TEST_MESSAGE("step " << step << ": bad " << r.bad_tets << ", " << r.cavities << " cavities of "
                                 << r.cavity_tets << " tets -> " << r.new_tets << " tets, " << r.new_points
                                 << " new points, growth " << r.growth_steps << ", optimised " << r.optimized_regions << ", worst dihedral "
                                 << r.worst_dihedral << ", " << r.seconds << " s, " << r.reason);
      BOOST_TEST_REQUIRE((r.status != RemeshStatus::failed));
      spoilt += r.bad_tets;
      BOOST_TEST(r.cavity_tets < n / 2); // local
      check_mesh(m);
    }
  BOOST_TEST(spoilt > 0u); // the moves did spoil tets: the remeshing was needed
}

BOOST_AUTO_TEST_CASE(an_impossible_move_changes_nothing)
{
  MovingMesh m = initial_mesh(box_with_ball());
  const VolumeMesh before = m.volume();
  // Through the box's wall: the ball's triangles would cross fixed faces.
  const auto [ids, to] = shifted_ball(m, {1.8, 0, 0});
  const RemeshReport r = m.move(ids, to);
  BOOST_TEST((r.status == RemeshStatus::failed));
  BOOST_TEST(!r.reason.empty());
  BOOST_TEST_MESSAGE("refused: " << r.reason);
  const VolumeMesh after = m.volume();
  BOOST_TEST((after.points == before.points));
  BOOST_TEST((after.tets == before.tets));
  check_mesh(m);
}

BOOST_AUTO_TEST_CASE(bad_arguments_are_refused_by_name)
{
  MovingMesh m = initial_mesh(box_with_ball());
  const VertexId free_vertex = static_cast<VertexId>(m.surface().points.size());
  BOOST_CHECK_THROW(m.move({free_vertex}, {{0, 0, 0}}), Error);
  BOOST_CHECK_THROW(m.move({0}, {{std::nan(""), 0, 0}}), Error);
  BOOST_CHECK_THROW(m.move({0, 1}, {{0, 0, 0}}), Error);
}

BOOST_AUTO_TEST_CASE(the_same_moves_give_the_same_mesh)
{
  MovingMesh a = initial_mesh(box_with_ball()), b = initial_mesh(box_with_ball());
  for (int step = 0; step < 2; ++step)
    {
      const auto [ids, to] = shifted_ball(a, {0.25, 0, 0});
      a.move(ids, to);
      b.move(ids, to);
    }
  BOOST_TEST((a.volume().points == b.volume().points));
  BOOST_TEST((a.volume().tets == b.volume().tets));
}

BOOST_AUTO_TEST_CASE(a_solid_meshed_inside_keeps_its_interface_between_two_regions)
{
  // The ball is a region of its own (a solid), so its triangles are an
  // interface with a tet on each side; cavities that cross it keep them
  // inside as constraints.
  MovingMesh m = initial_mesh(box_with_ball(), false);
  std::size_t crossed = 0, inside = 0;
  for (int step = 0; step < 4; ++step)
    {
      const auto [ids, to] = shifted_ball(m, {step < 2 ? 0.3 : -0.3, 0.1, 0});
      const RemeshReport r = m.move(ids, to);
      BOOST_TEST_MESSAGE("two regions, step " << step << ": " << r.cavities << " cavities of " << r.cavity_tets
                                              << " tets (" << r.inner_constraints << " interface triangles inside), worst dihedral "
                                              << r.worst_dihedral << " " << r.reason);
      BOOST_TEST_REQUIRE((r.status != RemeshStatus::failed));
      crossed += r.cavity_tets;
      inside += r.inner_constraints;
      const VolumeMesh v = m.volume();
      const SurfaceMesh &s = m.surface();
      std::map<FaceKey, std::vector<int>> sides;
      std::map<int, double> region_volume;
      for (std::size_t i = 0; i < v.tets.size(); ++i)
        {
          const auto &t = v.tets[i];
          BOOST_REQUIRE_EQUAL(orient3d(v.points[t[0]], v.points[t[1]], v.points[t[2]], v.points[t[3]]), 1);
          region_volume[v.regions[i]] += signed_volume(v.points[t[0]], v.points[t[1]], v.points[t[2]], v.points[t[3]]);
          for (unsigned int f = 0; f < 4; ++f)
            sides[make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4])].push_back(v.regions[i]);
        }
      BOOST_TEST_REQUIRE(region_volume.size() == 2u);
      double ball = 0;
      for (std::size_t k = 0; k < s.triangles.size(); ++k)
        {
          const auto &t = s.triangles[k];
          const auto &side = sides[make_face_key(t[0], t[1], t[2])];
          if (s.tags[k] == 2)
            {
              // An interface triangle: a face of two tets of different regions.
              BOOST_REQUIRE_EQUAL(side.size(), 2u);
              BOOST_REQUIRE(side[0] != side[1]);
              ball += signed_volume({0, 0, 0}, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
            }
          else
            BOOST_REQUIRE_EQUAL(side.size(), 1u);
        }
      // Each region fills exactly its own part: the ball, and the box less the ball.
      const double solid = std::min(region_volume.begin()->second, region_volume.rbegin()->second);
      BOOST_CHECK_CLOSE(solid, std::abs(ball), 1e-8);
      BOOST_CHECK_CLOSE(region_volume.begin()->second + region_volume.rbegin()->second, 64.0, 1e-8);
    }
  BOOST_TEST(crossed > 0u);
  BOOST_TEST(inside > 0u); // some cavity did hold interface triangles inside
}
