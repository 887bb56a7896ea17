// Algorithm 1 end to end: hand-built surfaces with exact coordinates and
// models of the shared corpus; every result is checked from its arrays
// alone (tests/mesh_properties.h).
#define BOOST_TEST_MODULE recover_boundary
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/read_off.h>
#include <intact/recovery/recover_boundary.h>

#include "mesh_properties.h"
#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

using namespace intact;

namespace
{
  /// Schönhardt's twisted prism: each side quad split along its reflex
  /// diagonal, so that no tetrahedralization without a Steiner point exists.
  SurfaceMesh
  schoenhardt(const double twist_degrees)
  {
    SurfaceMesh s;
    const double pi = std::acos(-1.0), t = twist_degrees * pi / 180;
    for (unsigned int i = 0; i < 3; ++i)
      s.points.push_back({std::cos(2 * pi * i / 3), std::sin(2 * pi * i / 3), 0});
    for (unsigned int i = 0; i < 3; ++i)
      s.points.push_back({std::cos(2 * pi * i / 3 + t), std::sin(2 * pi * i / 3 + t), 1});
    s.triangles = testing::prism_triangles();
    return s;
  }

  SurfaceMesh
  unit_cube()
  {
    SurfaceMesh s;
    for (int i = 0; i < 8; ++i)
      s.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return s;
  }
} // namespace

BOOST_AUTO_TEST_CASE(cube_is_recovered_without_steiner_points_left)
{
  const SurfaceMesh s = unit_cube();
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  testing::check_recovered_mesh(s, r.mesh);
  BOOST_TEST(r.report.boundary_steiner_points_remaining == 0u);
  BOOST_TEST(r.report.regions == 1u);
}

BOOST_AUTO_TEST_CASE(schoenhardt_prism_needs_one_interior_point)
{
  const SurfaceMesh s = schoenhardt(30);
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_MESSAGE(r.report.to_json());
  BOOST_TEST_REQUIRE(r.report.success);
  testing::check_recovered_mesh(s, r.mesh);
  // Six points admit no tetrahedralization of this prism: a Steiner point
  // was needed, and it ended in the interior.
  BOOST_TEST(r.report.missing_edges_after_flips > 0u);
  BOOST_TEST(r.report.interior_points >= 1u);
}

BOOST_AUTO_TEST_CASE(same_input_same_output)
{
  const SurfaceMesh s = schoenhardt(30);
  const BoundaryRecovery a = recover_boundary(s), b = recover_boundary(s);
  BOOST_TEST_REQUIRE(a.report.success);
  BOOST_TEST(a.mesh.points == b.mesh.points);
  BOOST_TEST(a.mesh.tets == b.mesh.tets);
}

BOOST_AUTO_TEST_CASE(bad_triangles_are_named)
{
  SurfaceMesh s = unit_cube();
  s.triangles[3] = {5, 7, 99};
  BOOST_CHECK_EXCEPTION(recover_boundary(s), Error, [](const Error &e) {
    return std::string(e.what()).find("triangle 3") != std::string::npos;
  });
  s = unit_cube();
  s.triangles[4] = {0, 1, 1};
  BOOST_CHECK_THROW(recover_boundary(s), Error);
}

// The hook a caller checks the triangles in while the Delaunay runs
// (intact-mesh): called once per run, after the Delaunay's progress and
// before any other phase's, and an exception from it ends the recovery.
BOOST_AUTO_TEST_CASE(after_delaunay_hook_comes_between_the_delaunay_and_the_flips)
{
  const SurfaceMesh s = schoenhardt(30);
  RecoveryOptions options;
  std::vector<std::string> events;
  options.progress = [&](const std::string &phase, std::size_t, std::size_t) {
    if (events.empty() || events.back() != phase)
      events.push_back(phase);
  };
  options.after_delaunay = [&] { events.push_back("hook"); };
  const BoundaryRecovery r = recover_boundary(s, options);
  BOOST_TEST_REQUIRE(r.report.success);
  BOOST_TEST_REQUIRE(events.size() >= 2u);
  BOOST_TEST(events[0] == "delaunay");
  BOOST_TEST(events[1] == "hook");
  BOOST_TEST(std::count(events.begin(), events.end(), "hook") == long(r.report.runs));
  const BoundaryRecovery plain = recover_boundary(s);
  BOOST_TEST(plain.mesh.tets == r.mesh.tets);

  struct Stop
  {};
  events.clear();
  options.after_delaunay = [&] {
    events.push_back("hook");
    throw Stop{};
  };
  BOOST_CHECK_THROW(recover_boundary(s, options), Stop);
  BOOST_TEST((events == std::vector<std::string>{"delaunay", "hook"}));
}

// The runs after the first copy its Delaunay instead of making it again:
// the structured box's paper's run stops for the planar route, and the
// planar run that follows must make the mesh a planar run from scratch
// makes.
BOOST_AUTO_TEST_CASE(a_second_run_from_the_first_runs_delaunay_is_a_run_from_scratch)
{
  const SurfaceMesh s = testing::grid_box(3);
  RecoveryOptions planar;
  planar.planar_patches = PlanarPatches::always;
  const BoundaryRecovery a = recover_boundary(s), b = recover_boundary(s, planar);
  BOOST_TEST_REQUIRE(a.report.success);
  BOOST_TEST_REQUIRE(b.report.success);
  BOOST_TEST(a.report.runs == 2u);
  BOOST_TEST(a.report.planar_patches == 1u);
  BOOST_TEST(b.report.runs == 1u);
  testing::check_recovered_mesh(s, a.mesh);
  BOOST_TEST(a.mesh.points == b.mesh.points);
  BOOST_TEST(a.mesh.tets == b.mesh.tets);
}

// Two threads for the final check give the same mesh and report as one:
// boot.obj's mesh has enough tet slots for the check to split.
BOOST_AUTO_TEST_CASE(threads_change_nothing_but_the_time)
{
  const SurfaceMesh s = read_surface(std::string(INTACT_CORPUS_DIR) + "/odedstein/boot.obj");
  RecoveryOptions one, two;
  two.threads = 2;
  const BoundaryRecovery a = recover_boundary(s, one), b = recover_boundary(s, two);
  BOOST_TEST_REQUIRE(a.report.success);
  BOOST_TEST_REQUIRE(b.report.success);
  BOOST_TEST(a.mesh.points == b.mesh.points);
  BOOST_TEST(a.mesh.tets == b.mesh.tets);
  BOOST_TEST(a.report.failures == b.report.failures);
  BOOST_TEST(a.report.tets > 65536u);
}

// Corpus models on which the whole pipeline succeeds today: each result
// must keep every property.  (The corpus run of all valid models, with the
// failures, is in test_corpus_recovery.)
BOOST_AUTO_TEST_CASE(corpus_models)
{
  for (const char *name : {"cgal/cube.off", "cgal/star.off", "cgal/3torus.off", "cgal/P.off", "cgal/elephant.off"})
    {
      BOOST_TEST_CONTEXT(name)
      {
        const SurfaceMesh s = read_off(std::string(INTACT_CORPUS_DIR) + "/" + name);
        const BoundaryRecovery r = recover_boundary(s);
        BOOST_TEST_REQUIRE(r.report.success);
        testing::check_recovered_mesh(s, r.mesh);
      }
    }
}

// The bundled default input: twelve twisted storeys, none meshable without
// Steiner points; the paper's edge order must leave none on the boundary.
BOOST_AUTO_TEST_CASE(twisted_tower)
{
  const SurfaceMesh s = read_off(std::string(INTACT_MESHES_DIR) + "/twisted_tower.off");
  for (const bool volume_points : {false, true})
    for (const SteinerOrder order : {SteinerOrder::paper, SteinerOrder::random})
      BOOST_TEST_CONTEXT("volume points " << volume_points << ", order " << int(order))
      {
        RecoveryOptions options;
        options.steiner_order = order;
        options.volume_points = volume_points;
        const BoundaryRecovery r = recover_boundary(s, options);
        BOOST_TEST_MESSAGE(r.report.to_json());
        BOOST_TEST_REQUIRE(r.report.success);
        testing::check_recovered_mesh(s, r.mesh);
        BOOST_TEST(r.report.steiner_points_on_edges > 0u);
        // Each Steiner point ended inside, or left the mesh (collapsed),
        // and each volume point stayed inside.
        BOOST_TEST(r.report.interior_points + r.report.collapsed_points <=
                   r.report.steiner_points_on_edges + r.report.steiner_points_on_faces + r.report.volume_points);
        BOOST_TEST(r.report.interior_points > 0u);
        if (!volume_points)
          BOOST_TEST(r.report.volume_points == 0u);
        else
          BOOST_TEST(r.report.missing_edges_after_volume_points < r.report.missing_edges_after_flips);
      }
}

// Nested shells: two regions by default, a hollow with a hole point, and a
// hole point on the surface is refused by name.
BOOST_AUTO_TEST_CASE(nested_shells_regions_and_holes)
{
  SurfaceMesh s = unit_cube();
  const SurfaceMesh inner = unit_cube();
  for (const Point3 &p : inner.points)
    s.points.push_back({0.3 + 0.4 * p[0], 0.3 + 0.4 * p[1], 0.3 + 0.4 * p[2]});
  for (const auto &t : inner.triangles)
    s.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  using testing::mesh_volume;
  const BoundaryRecovery both = recover_boundary(s);
  BOOST_TEST_REQUIRE(both.report.success);
  BOOST_TEST(both.report.regions == 2u);
  BOOST_TEST(mesh_volume(both.mesh) == 1.0, boost::test_tools::tolerance(1e-12));

  RecoveryOptions hollow;
  hollow.holes = {{0.5, 0.5, 0.5}};
  const BoundaryRecovery h = recover_boundary(s, hollow);
  BOOST_TEST_REQUIRE(h.report.success);
  BOOST_TEST(h.report.regions == 1u);
  BOOST_TEST(mesh_volume(h.mesh) == 1.0 - 0.064, boost::test_tools::tolerance(1e-12));

  // A hole point that names no cell is the caller's error, not a failed
  // recovery: on the surface, outside it, or leaving nothing to mesh.
  const auto refusal = [&s](const std::vector<Point3> &holes) -> std::string {
    RecoveryOptions options;
    options.holes = holes;
    try
      {
        recover_boundary(s, options);
      }
    catch (const HoleMarkerError &e)
      {
        return e.what();
      }
    return "";
  };
  BOOST_TEST(refusal({{0.3, 0.5, 0.5}}).find("hole point 0 at (0.29999999999999999, 0.5, 0.5) lies on the surface") !=
             std::string::npos);
  BOOST_TEST(refusal({{0.5, 0.5, 0.5}, {2, 2, 2}}).find("hole point 1 at (2, 2, 2) lies outside the meshed domain") !=
             std::string::npos);
  BOOST_TEST(refusal({{0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}}).find("leave no cell to mesh") != std::string::npos);
  BOOST_TEST(refusal({{0.5, 0.5, 0.5}, {0.5, 0.45, 0.5}}).empty()); // two points in one hole
}

// Solids that touch along edges (CAD assemblies; TetGen meshes them too):
// the exterior reaches a shared edge in several wedges.  Every input
// triangle is a face, each solid is a region of its own with its volume,
// and the recovery's own final check of the mesh passes.
BOOST_AUTO_TEST_CASE(solids_touching_along_edges)
{
  const double prism = std::sqrt(3.0) / 4; // area of the 60 degree triangle, height 1
  const std::vector<std::tuple<std::string, unsigned int, double>> cases = {
    {"edge", 2, 1.0}, {"checkerboard", 4, 1.0}, {"fan", 3, prism}};
  for (const auto &[kind, n_regions, volume] : cases)
    BOOST_TEST_CONTEXT(kind)
    {
      const SurfaceMesh s = testing::touching_solids(kind);
      const BoundaryRecovery r = recover_boundary(s);
      const std::string failure = r.report.failures.empty() ? "" : r.report.failures.front();
      BOOST_TEST_INFO(failure);
      BOOST_TEST_REQUIRE(r.report.success);
      testing::check_recovered_mesh(s, r.mesh);
      BOOST_TEST(r.report.boundary_steiner_points_remaining == 0u);
      BOOST_TEST(r.report.regions == n_regions);
      std::map<int, double> by_region;
      for (std::size_t i = 0; i < r.mesh.tets.size(); ++i)
        {
          const auto &t = r.mesh.tets[i];
          by_region[r.mesh.regions[i]] +=
            signed_volume(r.mesh.points[t[0]], r.mesh.points[t[1]], r.mesh.points[t[2]], r.mesh.points[t[3]]);
        }
      BOOST_TEST(by_region.size() == n_regions);
      for (const auto &[region, v] : by_region)
        BOOST_TEST(v == volume, boost::test_tools::tolerance(1e-12));
    }
}

// Region points (TetGen's region list, --region): the region holding each
// gets its id; regions nobody names follow the largest id; points that
// name no single region are refused by index.
BOOST_AUTO_TEST_CASE(region_markers_name_regions)
{
  SurfaceMesh s = unit_cube();
  for (const Point3 &p : unit_cube().points)
    s.points.push_back({0.3 + 0.4 * p[0], 0.3 + 0.4 * p[1], 0.3 + 0.4 * p[2]});
  for (const auto &t : unit_cube().triangles)
    s.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  auto volume_of = [](const VolumeMesh &m, const int region) {
    double v = 0;
    for (std::size_t i = 0; i < m.tets.size(); ++i)
      if (m.regions[i] == region)
        {
          const auto &t = m.tets[i];
          v += signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
        }
    return v;
  };
  const auto tolerance = boost::test_tools::tolerance(1e-12);
  RecoveryOptions named;
  named.regions = {{{0.5, 0.5, 0.5}, 7}, {{0.1, 0.1, 0.1}, 3}};
  const BoundaryRecovery both = recover_boundary(s, named);
  BOOST_TEST_REQUIRE(both.report.success);
  testing::check_recovered_mesh(s, both.mesh, false); // nested shells: the volume is checked per region
  BOOST_TEST(volume_of(both.mesh, 7) == 0.064, tolerance);
  BOOST_TEST(volume_of(both.mesh, 3) == 1 - 0.064, tolerance);
  BOOST_TEST(volume_of(both.mesh, 7) + volume_of(both.mesh, 3) == testing::mesh_volume(both.mesh), tolerance);

  // Only the inner cube named: the outer one follows with id 6.
  RecoveryOptions inner;
  inner.regions = {{{0.5, 0.5, 0.5}, 5}};
  const BoundaryRecovery one = recover_boundary(s, inner);
  BOOST_TEST_REQUIRE(one.report.success);
  BOOST_TEST(volume_of(one.mesh, 5) == 0.064, tolerance);
  BOOST_TEST(volume_of(one.mesh, 6) == 1 - 0.064, tolerance);

  // Refusals, each naming the point by index.
  auto refused = [&](const std::vector<RegionMarker> &markers, const std::vector<Point3> &holes, std::size_t index,
                     const std::string &what) {
    RecoveryOptions o;
    o.regions = markers;
    o.holes = holes;
    try
      {
        recover_boundary(s, o);
        BOOST_ERROR("no error for " << what);
      }
    catch (const RegionMarkerError &e)
      {
        BOOST_TEST(e.index == index);
        BOOST_TEST_INFO(e.what());
        BOOST_TEST(std::string(e.what()).find(what) != std::string::npos);
      }
  };
  refused({{{0.3, 0.5, 0.5}, 2}}, {}, 0, "lies on input triangle");
  refused({{{0.5, 0.5, 0.5}, 2}, {{2, 2, 2}, 4}}, {}, 1, "lies outside the meshed domain");
  refused({{{0.5, 0.5, 0.5}, 2}}, {{0.5, 0.5, 0.5}}, 0, "lies outside the meshed domain (or in a hole)");
  refused({{{0.1, 0.1, 0.1}, 2}, {{0.9, 0.9, 0.9}, 4}}, {}, 1, "gives id 4 to the region that region point 0 gave id 2");
  refused({{{0.1, 0.1, 0.1}, 0}}, {}, 0, "region ids start at 1");
}
