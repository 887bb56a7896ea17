// Interior refinement and optimisation (paper Steps 6 and 8) on recovered
// meshes: the boundary stays exactly the input, new points stay strictly
// inside, regions keep their volumes, the quality rises, the hard cases
// terminate, and the result is reproducible.
#define BOOST_TEST_MODULE refinement
#include <intact/geometry/mesh_quality.h>
#include <intact/io/read_off.h>
#include <intact/refinement/refine_interior.h>
#include <intact/refinement/refine_mesh.h>

#include "mesh_properties.h"
#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <string>

using namespace intact;

namespace
{
  using testing::add_welded_box;

  SurfaceMesh
  box(const Point3 &lo, const Point3 &hi)
  {
    SurfaceMesh s;
    add_welded_box(s, lo, hi);
    return s;
  }

  /// A triangular prism over (0,0), (1,0), (cos a, sin a): an input angle of a degrees along z.
  SurfaceMesh
  wedge(const double degrees)
  {
    const double a = degrees * std::acos(-1.0) / 180;
    SurfaceMesh s;
    for (const double z : {0.0, 1.0})
      {
        s.points.push_back({0, 0, z});
        s.points.push_back({1, 0, z});
        s.points.push_back({std::cos(a), std::sin(a), z});
      }
    s.triangles = testing::prism_triangles();
    return s;
  }

  VolumeMesh
  recovered(const SurfaceMesh &s, const RecoveryOptions &options = {})
  {
    BoundaryRecovery r = recover_boundary(s, options);
    BOOST_REQUIRE(r.report.success);
    return r.mesh;
  }

  MeshRefinementOptions
  with_size(const double h)
  {
    MeshRefinementOptions o;
    o.refinement.size = h;
    return o;
  }

  /// Volume of the tets of each region.
  std::map<int, double>
  region_volumes(const VolumeMesh &m)
  {
    std::map<int, double> v;
    for (std::size_t i = 0; i < m.tets.size(); ++i)
      {
        const auto &t = m.tets[i];
        v[m.regions[i]] += signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
      }
    return v;
  }

  /// Exactly inside the box [lo, hi], not on its faces.
  bool
  strictly_inside(const Point3 &p, const Point3 &lo, const Point3 &hi)
  {
    for (int k = 0; k < 3; ++k)
      if (!(lo[k] < p[k] && p[k] < hi[k]))
        return false;
    return true;
  }
} // namespace

// Without a size the size is graded from the boundary edges, and a point
// in the diametral ball of a nearby boundary triangle is nearer it than
// that: the refinement refuses it.  In a slab thinner than its triangles
// every point is in such a ball, so nothing goes in; with a size finer
// than the triangles points are needed near them, and they do go in.
BOOST_AUTO_TEST_CASE(graded_refinement_keeps_out_of_diametral_balls)
{
  const SurfaceMesh s = box({0, 0, 0}, {1, 1, 0.3});
  const VolumeMesh m = recovered(s);
  DomainMesh graded = make_domain_mesh(s, m);
  const RefinementReport r = refine_interior(graded, {});
  DomainMesh sized = make_domain_mesh(s, m);
  RefinementOptions fine;
  fine.size = 0.1;
  const RefinementReport q = refine_interior(sized, fine);
  BOOST_TEST_MESSAGE("slab: graded " << r.inserted << " points, " << r.rejected_boundary
                                     << " refused near the boundary; size 0.1: " << q.inserted << " points");
  BOOST_TEST(r.rejected_boundary > 0u);
  BOOST_TEST(r.inserted == 0u);
  BOOST_TEST(q.inserted > 100u);
}

BOOST_AUTO_TEST_CASE(cube_refined_to_a_size_keeps_its_boundary)
{
  const SurfaceMesh s = box({0, 0, 0}, {1, 1, 1});
  VolumeMesh m = recovered(s);
  const MeshRefinementReport r = refine_mesh(s, m, with_size(0.2));
  testing::check_recovered_mesh(s, m);
  BOOST_TEST(!r.refinement.point_limit_reached);
  // The cube's recovery adds no point, so only refinement's and
  // optimisation's points are there, and none was collapsed.
  BOOST_TEST(r.optimization.collapsed == 0u);
  BOOST_TEST(r.refinement.inserted + r.optimization.inserted == m.points.size() - s.points.size());
  // A mesh of edge 0.2 in the unit cube has about 1.5 / 0.2^3 = 190 vertices.
  BOOST_TEST(m.points.size() > 60u);
  BOOST_TEST(m.points.size() < 2000u);
  for (std::size_t v = s.points.size(); v < m.points.size(); ++v)
    BOOST_TEST_REQUIRE(strictly_inside(m.points[v], {0, 0, 0}, {1, 1, 1}));
  // The size was asked for: the tets' circumradii are bounded by 0.75 h
  // where the refinement could act, so edges between two new points are
  // short; edges to the 8 corners cannot be (the boundary has no other
  // vertex to offer).
  std::size_t long_interior_edges = 0, interior_edges = 0;
  for (const auto &t : m.tets)
    for (const auto &e : tet_numbering::edge_vertex)
      {
        const Point3 &a = m.points[t[e[0]]], &b = m.points[t[e[1]]];
        const double l = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                   (a[2] - b[2]) * (a[2] - b[2]));
        if (t[e[0]] >= s.points.size() && t[e[1]] >= s.points.size())
          {
            ++interior_edges;
            long_interior_edges += l > 0.3;
          }
      }
  BOOST_TEST_MESSAGE("cube: " << m.points.size() << " points, " << long_interior_edges << " of " << interior_edges
                              << " interior edge slots longer than 1.5 h");
  BOOST_TEST(interior_edges > 100u);
  BOOST_TEST(long_interior_edges * 20 < interior_edges);
}

BOOST_AUTO_TEST_CASE(nested_regions_keep_their_volumes)
{
  SurfaceMesh s = box({0, 0, 0}, {3, 3, 3});
  add_welded_box(s, {1, 1, 1}, {2, 2, 2});
  VolumeMesh m = recovered(s);
  const auto before = region_volumes(m);
  BOOST_REQUIRE_EQUAL(before.size(), 2u);
  refine_mesh(s, m, with_size(0.5));
  testing::check_recovered_mesh(s, m, false);
  const auto after = region_volumes(m);
  BOOST_REQUIRE_EQUAL(after.size(), 2u);
  for (const auto &[region, volume] : before)
    BOOST_TEST(after.at(region) == volume, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(after.at(m.regions[0]) > 0);
  BOOST_TEST(m.points.size() > s.points.size() + 100);
}

// Solids touching along edges: refinement and optimisation keep each
// solid's volume and every input triangle, and add points strictly inside.
BOOST_AUTO_TEST_CASE(touching_solids_keep_their_volumes)
{
  for (const std::string kind : {"edge", "checkerboard", "fan"})
    BOOST_TEST_CONTEXT(kind)
    {
      const SurfaceMesh s = testing::touching_solids(kind);
      VolumeMesh m = recovered(s);
      const auto before = region_volumes(m);
      const MeshRefinementReport r = refine_mesh(s, m, with_size(0.25));
      testing::check_recovered_mesh(s, m);
      BOOST_TEST(!r.refinement.point_limit_reached);
      BOOST_TEST(m.points.size() > s.points.size() + 20);
      const auto after = region_volumes(m);
      BOOST_TEST_REQUIRE(after.size() == before.size());
      for (const auto &[region, volume] : before)
        BOOST_TEST(after.at(region) == volume, boost::test_tools::tolerance(1e-9));
    }
}

// A box whose faces are 3 x 3 grids (a structured CAD box): the first
// optimisation leaves no tet below its 20 degree bound, and the runs at a
// raised bound take the worst angle well past it without lowering the
// mean gamma.  A run that gains nothing is undone: on the plain cube the
// mesh is exactly the one made without them.
BOOST_AUTO_TEST_CASE(raised_bounds_lift_clean_meshes)
{
  const MeshRefinementOptions off;
  MeshRefinementOptions on;
  on.optimization.raise_step = 5;
  const SurfaceMesh grid = testing::grid_box(3);
  VolumeMesh a = recovered(grid), b = a;
  refine_mesh(grid, a, off);
  const MeshRefinementReport r = refine_mesh(grid, b, on);
  testing::check_recovered_mesh(grid, b);
  const QualityStatistics qa = measure_quality(a.points, a.tets), qb = measure_quality(b.points, b.tets);
  BOOST_TEST_MESSAGE("grid box: worst " << qa.dihedral_min << " -> " << qb.dihedral_min << " degrees, mean gamma "
                                        << qa.gamma_avg << " -> " << qb.gamma_avg << " in "
                                        << r.optimization.raised_stages << " raised runs");
  BOOST_TEST(qa.dihedral_min >= 20.0);
  BOOST_TEST(r.optimization.raised_stages > 0u);
  BOOST_TEST(qb.dihedral_min > qa.dihedral_min + 5);
  BOOST_TEST(qb.gamma_avg >= qa.gamma_avg);

  const SurfaceMesh cube = box({0, 0, 0}, {1, 1, 1});
  VolumeMesh c = recovered(cube), d = c;
  refine_mesh(cube, c, off);
  BOOST_TEST_REQUIRE(measure_quality(c.points, c.tets).dihedral_min >= 20.0); // so a raised run is tried
  const MeshRefinementReport rc = refine_mesh(cube, d, on);
  BOOST_TEST(rc.optimization.raised_stages == 0u);
  BOOST_TEST(c.points == d.points);
  BOOST_TEST(c.tets == d.tets);
}

// After the polish, the last step on the worst tets runs again where the
// polish's flips changed the tet that stopped it (worst_tet_passes): on
// plates whose faces are 8 x 8 and 9 x 9 grids of 4:1 rectangles, a free
// vertex that could not climb before the polish can after it.  Which of the
// two plates shows it depends on the steps before (session 23: the 8 x 8,
// 15.67 -> 16.64 degrees; session 24's plane flips: the 9 x 9), so the test
// asks it of one of them, and that the passes lower neither.
BOOST_AUTO_TEST_CASE(passes_after_the_polish_raise_the_worst_angle)
{
  double best_gain = 0;
  for (const int n : {8, 9})
    {
      SurfaceMesh plate = testing::grid_box(n);
      for (Point3 &p : plate.points)
        p = {2 * p[0], p[1], 0.5 * p[2]};
      MeshRefinementOptions once, again;
      once.refinement.radius_edge_bound = again.refinement.radius_edge_bound = 1.4;
      once.optimization.worst_tet_passes = 0;
      VolumeMesh a = recovered(plate), b = a;
      const MeshRefinementReport ra = refine_mesh(plate, a, once), rb = refine_mesh(plate, b, again);
      testing::check_recovered_mesh(plate, b);
      const QualityStatistics qa = measure_quality(a.points, a.tets), qb = measure_quality(b.points, b.tets);
      BOOST_TEST_MESSAGE("plate " << n << " x " << n << ": worst " << qa.dihedral_min << " -> " << qb.dihedral_min
                                  << " degrees, mean gamma " << qa.gamma_avg << " -> " << qb.gamma_avg << " in "
                                  << rb.optimization.worst_tet_passes << " passes");
      BOOST_TEST(ra.optimization.worst_tet_passes == 0u);
      BOOST_TEST(qb.dihedral_min >= qa.dihedral_min);
      if (rb.optimization.worst_tet_passes > 0)
        best_gain = std::max(best_gain, qb.dihedral_min - qa.dihedral_min);
    }
  BOOST_TEST(best_gain > 0.5);
}

BOOST_AUTO_TEST_CASE(twisted_tower_quality_rises)
{
  const SurfaceMesh s = read_off(INTACT_MESHES_DIR "/twisted_tower.off");
  // The paper's recovery, whose Steiner points leave slivers: with volume
  // points, or flips that keep the segments clear, the tower starts near 9
  // to 17 degrees, and there is little to repair.
  RecoveryOptions paper;
  paper.volume_points = false;
  paper.flip_eligibility = false;
  VolumeMesh m = recovered(s, paper);
  const QualityStatistics before = measure_quality(m.points, m.tets);
  const MeshRefinementReport r = refine_mesh(s, m);
  testing::check_recovered_mesh(s, m);
  const QualityStatistics after = measure_quality(m.points, m.tets);
  BOOST_TEST_MESSAGE("tower: dihedral min " << before.dihedral_min << " -> " << after.dihedral_min << ", gamma avg "
                                            << before.gamma_avg << " -> " << after.gamma_avg);
  BOOST_TEST(after.dihedral_min > 5.0);
  BOOST_TEST(after.dihedral_min > 10 * before.dihedral_min);
  BOOST_TEST(after.gamma_avg > before.gamma_avg);
  BOOST_TEST(after.sharp_angle_histogram.back() == 0u);
  BOOST_TEST(r.optimization.edge_removals + r.optimization.flips_23 + r.optimization.smoothed > 0u);
}

BOOST_AUTO_TEST_CASE(hard_cases_terminate_with_the_boundary_intact)
{
  struct Case
  {
    const char *name;
    SurfaceMesh surface;
    double size;
  };
  const std::vector<Case> cases = {{"thin slab", box({0, 0, 0}, {1, 1, 0.01}), 0.05},
                                   {"needle", box({0, 0, 0}, {0.01, 0.01, 1}), 0.05},
                                   {"1 degree wedge", wedge(1.0), 0.1},
                                   {"0.1 degree wedge", wedge(0.1), 0},
                                   {"flat box, tiny size", box({0, 0, 0}, {1, 1, 0.1}), 0.02}};
  for (const Case &c : cases)
    {
      BOOST_TEST_CONTEXT(c.name)
      {
        VolumeMesh m = recovered(c.surface);
        const MeshRefinementReport r = refine_mesh(c.surface, m, with_size(c.size));
        testing::check_recovered_mesh(c.surface, m);
        BOOST_TEST(!r.refinement.point_limit_reached);
        BOOST_TEST_MESSAGE(c.name << ": " << r.refinement.inserted << " points, "
                                  << r.refinement.rejected_boundary + r.refinement.rejected_spacing << " refused");
      }
    }
}

BOOST_AUTO_TEST_CASE(point_limit_is_honoured)
{
  const SurfaceMesh s = box({0, 0, 0}, {1, 1, 1});
  VolumeMesh m = recovered(s);
  MeshRefinementOptions o = with_size(0.02);
  o.refinement.max_points = 100;
  const MeshRefinementReport r = refine_mesh(s, m, o);
  BOOST_TEST(r.refinement.point_limit_reached);
  BOOST_TEST(r.refinement.inserted == 100u);
  testing::check_recovered_mesh(s, m);
}

BOOST_AUTO_TEST_CASE(refinement_is_deterministic)
{
  const SurfaceMesh s = read_off(INTACT_MESHES_DIR "/twisted_tower.off");
  VolumeMesh a = recovered(s), b = recovered(s);
  BOOST_TEST_REQUIRE((a.points == b.points));
  refine_mesh(s, a, with_size(0.3));
  refine_mesh(s, b, with_size(0.3));
  // Double parentheses: one exact comparison of the whole vectors, not
  // Boost.Test's element-wise collection comparison.
  BOOST_TEST((a.points == b.points));
  BOOST_TEST((a.tets == b.tets));
  BOOST_TEST((a.regions == b.regions));
}
