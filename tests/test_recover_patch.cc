// Planar patches recovered by re-meshing the tets that cross them
// (recovery/recover_patch_by_cavity.h): every patch triangle becomes a
// constrained face, no vertex goes, only interior points are added, and a
// refused patch leaves the mesh exactly as it was.
#define BOOST_TEST_MODULE recover_patch
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/recovery/coplanar_patches.h>
#include <intact/recovery/recover_patch_by_cavity.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

#include "mesh_properties.h"
#include "test_support.h"

using namespace intact;
using namespace intact::testing;

namespace
{
  constexpr unsigned int n_rim = 12;

  /// A flat ellipse (10 by 1, in z = 0) triangulated as a fan of long thin
  /// triangles from its vertex 0, with points above and below it.  The
  /// Delaunay mesh of these points triangulates the ellipse its own way.
  struct Fan
  {
    SurfaceMesh surface;
    TetMesh mesh;

    Fan()
    {
      for (unsigned int k = 0; k < n_rim; ++k)
        {
          const double a = 2 * M_PI * k / n_rim;
          surface.points.push_back({10 * std::cos(a), std::sin(a), 0});
        }
      for (unsigned int k = 1; k + 1 < n_rim; ++k)
        {
          surface.triangles.push_back({0, k, k + 1});
          surface.tags.push_back(0);
        }
      std::vector<Point3> all = surface.points;
      for (const double x : {-7.0, -2.5, 2.5, 7.0})
        for (const double z : {0.6, -0.6})
          all.push_back({x, 0.1, z});
      mesh = std::move(delaunay_tetrahedralize(all, {}).mesh);
    }

    std::vector<std::size_t>
    missing()
    {
      std::vector<std::size_t> m;
      std::vector<TetId> scratch;
      for (std::size_t k = 0; k < surface.triangles.size(); ++k)
        {
          const auto &t = surface.triangles[k];
          if (find_face(mesh, t[0], t[1], t[2], scratch) == invalid_face)
            m.push_back(k);
        }
      return m;
    }

    PatchInput
    input(const std::vector<std::size_t> &triangles) const
    {
      PatchInput in;
      for (int i = 0; i < 3; ++i)
        in.plane[i] = surface.points[surface.triangles[0][i]];
      for (const std::size_t k : triangles)
        in.triangles.push_back(surface.triangles[k]);
      return in;
    }
  };

  /// CGAL's cube.off, whose face diagonals Delaunay and flips partly miss.
  SurfaceMesh
  cgal_cube()
  {
    SurfaceMesh s;
    s.points = {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}};
    s.triangles = {{0, 1, 3}, {3, 1, 2}, {0, 4, 1}, {1, 4, 5}, {3, 2, 7}, {7, 2, 6},
                   {4, 0, 3}, {7, 4, 3}, {6, 4, 7}, {6, 5, 4}, {1, 5, 6}, {2, 1, 6}};
    s.tags.assign(s.triangles.size(), 0);
    return s;
  }
} // namespace

BOOST_AUTO_TEST_CASE(a_fan_the_delaunay_mesh_misses_is_recovered)
{
  Fan fan;
  const std::vector<std::size_t> missing = fan.missing();
  BOOST_TEST_REQUIRE(missing.size() >= 3u); // the test must have something to do
  const std::size_t n_vertices = fan.mesh.n_vertices();
  FeasibleRegionSolver solver;
  std::size_t added = 0;
  for (const auto &patch : coplanar_patches(fan.mesh, fan.surface, missing))
    {
      const PatchRecovery r = recover_patch_by_cavity(fan.mesh, fan.input(patch), solver);
      BOOST_TEST_REQUIRE((r.status == PatchRecovery::Status::recovered), r.reason);
      BOOST_TEST(r.new_points <= 2u);
      BOOST_TEST(r.cavity_tets > 0u);
      added += r.new_points;
    }
  const ValidityReport v = check_validity(fan.mesh);
  BOOST_TEST_REQUIRE(v.valid(), v.summary());
  BOOST_TEST(fan.missing().empty());
  std::vector<TetId> scratch;
  for (const auto &t : fan.surface.triangles)
    {
      const FaceRef r = find_face(fan.mesh, t[0], t[1], t[2], scratch);
      BOOST_TEST_REQUIRE(r != invalid_face);
      BOOST_TEST(is_face_constrained(fan.mesh, r));
    }
  // Every old vertex is still used; the new ones lie off the plane.
  BOOST_TEST(fan.mesh.n_vertices() == n_vertices + added);
  for (VertexId x = 0; x < fan.mesh.n_vertices(); ++x)
    BOOST_TEST(fan.mesh.vertex_tet(x) != invalid_tet);
  for (VertexId x = static_cast<VertexId>(n_vertices); x < fan.mesh.n_vertices(); ++x)
    BOOST_TEST(fan.mesh.point(x)[2] != 0.0);
}

BOOST_AUTO_TEST_CASE(patches_join_across_missing_coplanar_edges_only)
{
  Fan fan;
  const std::vector<std::size_t> missing = fan.missing();
  std::vector<TetId> scratch;
  for (const auto &patch : coplanar_patches(fan.mesh, fan.surface, missing))
    {
      BOOST_TEST(std::is_sorted(patch.begin(), patch.end()));
      // Triangles k and k + 1 of the fan share edge 0-(k + 2); they are in
      // one patch exactly when that edge is missing.
      for (std::size_t i = 0; i + 1 < patch.size(); ++i)
        if (patch[i + 1] == patch[i] + 1)
          BOOST_TEST(find_edge_tet(fan.mesh, 0, static_cast<VertexId>(patch[i] + 2), scratch) == invalid_tet);
    }
}

BOOST_AUTO_TEST_CASE(a_patch_whose_outline_is_missing_changes_nothing)
{
  Fan fan;
  // The big triangle 0-4-8 is in the plane; some of its edges cross the
  // Delaunay mesh's own triangulation of the ellipse.
  fan.surface.triangles.push_back({0, 4, 8});
  std::vector<TetId> scratch;
  const bool outline_missing = find_edge_tet(fan.mesh, 0, 4, scratch) == invalid_tet ||
                               find_edge_tet(fan.mesh, 4, 8, scratch) == invalid_tet ||
                               find_edge_tet(fan.mesh, 0, 8, scratch) == invalid_tet;
  BOOST_TEST_REQUIRE(outline_missing);
  const auto before = tets_by_coordinates(fan.mesh);
  FeasibleRegionSolver solver;
  const PatchRecovery r =
    recover_patch_by_cavity(fan.mesh, fan.input({fan.surface.triangles.size() - 1}), solver);
  BOOST_TEST((r.status == PatchRecovery::Status::not_recovered));
  BOOST_TEST(r.reason.find("outline edge") != std::string::npos, r.reason);
  BOOST_TEST((tets_by_coordinates(fan.mesh) == before));
}

BOOST_AUTO_TEST_CASE(a_constrained_edge_through_the_patch_is_never_removed)
{
  Fan fan;
  // An edge from above to below the ellipse that crosses it inside.
  std::vector<TetId> scratch;
  VertexId above = invalid_vertex, below = invalid_vertex;
  for (VertexId a = n_rim; a < n_rim + 8 && above == invalid_vertex; a += 2)
    if (find_edge_tet(fan.mesh, a, a + 1, scratch) != invalid_tet)
      above = a, below = a + 1;
  BOOST_TEST_REQUIRE(above != invalid_vertex);
  BOOST_TEST_REQUIRE(mark_edge_constrained(fan.mesh, above, below, scratch));
  const std::vector<std::size_t> missing = fan.missing();
  const auto before = tets_by_coordinates(fan.mesh);
  FeasibleRegionSolver solver;
  // The whole fan as one patch: its cavity holds the vertical edge.
  PatchInput in = fan.input(missing);
  const PatchRecovery r = recover_patch_by_cavity(fan.mesh, in, solver);
  BOOST_TEST((r.status == PatchRecovery::Status::not_recovered));
  BOOST_TEST(r.reason.find("constrained edge") != std::string::npos, r.reason);
  BOOST_TEST((tets_by_coordinates(fan.mesh) == before));
  BOOST_TEST(find_edge_tet(fan.mesh, above, below, scratch) != invalid_tet);
}

BOOST_AUTO_TEST_CASE(same_input_same_mesh)
{
  Fan a, b;
  FeasibleRegionSolver solver;
  for (Fan *f : {&a, &b})
    for (const auto &patch : coplanar_patches(f->mesh, f->surface, f->missing()))
      recover_patch_by_cavity(f->mesh, f->input(patch), solver);
  BOOST_TEST(a.mesh.n_vertices() == b.mesh.n_vertices());
  BOOST_TEST(a.mesh.n_tet_slots() == b.mesh.n_tet_slots());
  for (TetId t = 0; t < a.mesh.n_tet_slots(); ++t)
    BOOST_TEST((a.mesh.tet(t) == b.mesh.tet(t)));
  for (VertexId v = 0; v < a.mesh.n_vertices(); ++v)
    BOOST_TEST((a.mesh.point(v) == b.mesh.point(v)));
}

BOOST_AUTO_TEST_CASE(an_elliptic_cylinder_with_fan_caps_is_recovered)
{
  // A CAD-style solid: both caps are fans of long thin triangles.
  SurfaceMesh s;
  for (const double z : {0.0, 3.0})
    for (unsigned int k = 0; k < n_rim; ++k)
      {
        const double a = 2 * M_PI * k / n_rim;
        s.points.push_back({10 * std::cos(a), std::sin(a), z});
      }
  const VertexId top = n_rim;
  for (VertexId k = 1; k + 1 < n_rim; ++k)
    {
      s.triangles.push_back({0, k + 1, k});
      s.triangles.push_back({top, top + k, top + k + 1});
    }
  for (VertexId k = 0; k < n_rim; ++k)
    {
      const VertexId k1 = (k + 1) % n_rim;
      s.triangles.push_back({k, k1, top + k1});
      s.triangles.push_back({k, top + k1, top + k});
    }
  s.tags.assign(s.triangles.size(), 0);
  // The paper's route alone, with the paper's plain flips and its Step 4,
  // leaves Steiner points in the caps: it fails, honestly.
  RecoveryOptions never;
  never.planar_patches = PlanarPatches::never;
  never.plane_flips = false;
  never.flip_eligibility = false;
  never.deep_flips = DeepFlips::never;
  never.segment_point_removal = false;
  const BoundaryRecovery without = recover_boundary(s, never);
  BOOST_TEST(!without.report.success);
  BOOST_TEST(!without.report.failures.empty());
  BOOST_TEST(without.mesh.tets.empty());
  BOOST_TEST(without.report.planar_patches == 0u);
  // Removing the edge points again before the facets (the default Step 4)
  // finishes that same route, without deep flips or patches.
  RecoveryOptions removal = never;
  removal.segment_point_removal = true;
  const BoundaryRecovery removed = recover_boundary(s, removal);
  BOOST_TEST_REQUIRE(removed.report.success, removed.report.to_json());
  BOOST_TEST(removed.report.planar_patches == 0u);
  BOOST_TEST(removed.report.deep_flips == 0u);
  BOOST_TEST(removed.report.segment_points_removed > 0u);
  check_recovered_mesh(s, removed.mesh);
  // Deep flips, raised one depth at a time for the edges still missing,
  // finish it without patches.
  never.deep_flips = DeepFlips::when_needed;
  const BoundaryRecovery deep = recover_boundary(s, never);
  BOOST_TEST_REQUIRE(deep.report.success, deep.report.to_json());
  BOOST_TEST(deep.report.planar_patches == 0u);
  BOOST_TEST(deep.report.deep_flips == 1u);
  // With the paper's plain flips and no plane flips the recovery runs
  // again with planar patches, and finishes.
  RecoveryOptions no_plane_flips;
  no_plane_flips.plane_flips = false;
  no_plane_flips.flip_eligibility = false;
  no_plane_flips.deep_flips = DeepFlips::never;
  const BoundaryRecovery r = recover_boundary(s, no_plane_flips);
  BOOST_TEST_REQUIRE(r.report.success, r.report.to_json());
  BOOST_TEST(r.report.planar_patches == 1u);
  BOOST_TEST(r.report.missing_faces_after_flips > 0u);
  BOOST_TEST(r.report.faces_recovered_by_cavity > 0u);
  BOOST_TEST(r.report.boundary_steiner_points_remaining == 0u);
  check_recovered_mesh(s, r.mesh);
  // By default the second run recovers the caps' edges by flips in their
  // planes, with interior points only: no Steiner point enters the plane.
  const BoundaryRecovery flips = recover_boundary(s);
  BOOST_TEST_REQUIRE(flips.report.success, flips.report.to_json());
  BOOST_TEST(flips.report.planar_patches == 1u);
  BOOST_TEST(flips.report.plane_flip_points > 0u);
  BOOST_TEST(flips.report.missing_edges_after_delaunay > 0u);
  BOOST_TEST(flips.report.missing_edges_after_flips == 0u);
  BOOST_TEST(flips.report.steiner_points_on_edges == 0u);
  BOOST_TEST(flips.report.steiner_points_on_faces == 0u);
  check_recovered_mesh(s, flips.mesh);
}

BOOST_AUTO_TEST_CASE(a_cube_keeps_the_papers_route_unless_asked)
{
  const SurfaceMesh s = cgal_cube();
  RecoveryOptions paper_options;
  paper_options.plane_flips = false;
  paper_options.volume_points = false; // else one interior point takes the diagonals, and no face is left for patches
  const BoundaryRecovery paper = recover_boundary(s, paper_options);
  BOOST_TEST_REQUIRE(paper.report.success, paper.report.to_json());
  BOOST_TEST(paper.report.planar_patches == 0u);
  BOOST_TEST(paper.report.faces_recovered_by_cavity == 0u);
  check_recovered_mesh(s, paper.mesh);
  RecoveryOptions always = paper_options;
  always.planar_patches = PlanarPatches::always;
  const BoundaryRecovery patches = recover_boundary(s, always);
  BOOST_TEST_REQUIRE(patches.report.success, patches.report.to_json());
  BOOST_TEST(patches.report.planar_patches == 1u);
  BOOST_TEST_REQUIRE(patches.report.missing_faces_after_flips > 0u); // else "always" tested nothing
  BOOST_TEST(patches.report.faces_recovered_by_cavity == patches.report.missing_faces_after_flips);
  check_recovered_mesh(s, patches.mesh);
}

BOOST_AUTO_TEST_CASE(a_cube_keeps_no_volume_point_it_does_not_need)
{
  // The same cube: its two missing diagonals are recovered each with one
  // interior point and flips (Step 3, volume points); once the boundary is
  // complete both points are collapsed onto a neighbour, leaving a mesh of
  // the eight corners alone, as TetGen's.
  const SurfaceMesh s = cgal_cube();
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success, r.report.to_json());
  BOOST_TEST(r.report.missing_edges_after_flips > 0u);
  BOOST_TEST(r.report.missing_edges_after_volume_points == 0u);
  BOOST_TEST(r.report.volume_points > 0u);
  BOOST_TEST(r.report.volume_points_removed == r.report.volume_points);
  BOOST_TEST(r.report.steiner_points_on_edges == 0u);
  BOOST_TEST(r.report.interior_points == 0u);
  BOOST_TEST(r.mesh.points.size() == 8u);
  check_recovered_mesh(s, r.mesh);
}
