// Algorithm 1 on every valid OFF, OBJ and STL model of the test data
// (tests/data/SOURCES.tsv, valid_solid == yes).  A success must
// keep every property (tests/mesh_properties.h); a failure must be honest:
// reasons given, no mesh returned.  The models that succeed today are a
// floor: losing one is a regression.  Prints the paper's Table 2 per model.
// Each recovered mesh is then refined (paper Steps 6 and 8) and checked again.
#define BOOST_TEST_MODULE corpus_recovery
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/validate_surface.h>
#include <intact/geometry/mesh_quality.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include "mesh_properties.h"

#include "corpus_manifest.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>

using namespace intact;

namespace
{
  using testing::corpus;


  const std::vector<std::string> must_succeed = {
    "cgal/regular_tetrahedron.off", "cgal/cube.off", "cgal/star.off", "cgal/3torus.off", "cgal/P.off",
    "cgal/hole.off", "cgal/u.off", "cgal/mpi_triang.off", "cgal/double-torus-example.off", "cgal/elephant.off",
    "cgal/am.off", "cgal/blob-closed.off", "cgal/cactus.off", "cgal/eight.off", "cgal/helmet.off", "cgal/knot.off",
    "cgal/knot1.off", "cgal/pinion_small.off", "cgal/sphere.off", "cgal/step.off", "polyfem/left_box.obj",
    "polyfem/middle_box.obj", "polyfem/right_box.obj", "draco/multiple_tetrahedrons.obj",
    "cgal/rotor.off", "cgal/anchor_dense.off", "cgal/sphere.stl", "cgal/pipe.off",
    // Their last locked points are meshed away with their neighbourhood
    // (remesh_locked_point(), session 4).
    "cgal/pinion.off", "cgal/triceratops.off",
    // CAD models whose planar faces are recovered by re-meshing the
    // cavities that cross them (recover_patch_by_cavity(), session 6).
    "cgal/part.off", "cgal/handle.off",
    // Its last Steiner point had a sliver tile along its edge (session 7,
    // recover_facet's find_tiling refuses them).
    "odedstein/boot.obj",
    // CAD models whose planes' edges are recovered by flips in the plane
    // with interior points (flip_in_plane(), session 8).
    "cgal/oblong.off", "cgal/spool.off", "cgal/dragknob.off",
    // Recovered once a stuck edge is also flipped from its other end, and
    // failures run again with deep flips (remove_edge_recursively(),
    // session 9): hand.off by the first, joint.off by the second.
    "cgal/hand.off", "cgal/joint.off",
    // Recovered once flips are tried again around one interior point near
    // each stuck edge (recover_edge_by_volume_point(), session 10).
    "cgal/anchor.off",
    // Recovered once the Steiner points on edges are removed again before
    // the facets, while only edges are constraints (remove_segment_point(),
    // session 17).
    "cgal/cheese.off"};

  /// Worst dihedral angles (degrees) that `refine_mesh()` reaches today on
  /// some models, where TetGen -pYq1.4 gets 3.1, 6.7, 6.4 and 7.5 (doc/quality.md):
  /// falling below is a regression.  am.off is the flat-cap case
  /// (remove_by_insertion()).
  const std::vector<std::pair<std::string, double>> refined_dihedral_floor = {
    {"cgal/am.off", 5.0}, {"cgal/elephant.off", 10.0}, {"cgal/knot1.off", 10.0}, {"cgal/sphere.off", 15.0},
    // Flat caps of two boundary faces or four boundary vertices removed
    // through the star of their flat inner edge (session 8): 0.37 and 0.96
    // degrees without it, 0.84 and 1.63 with it.
    {"odedstein/boot.obj", 0.7}};

  /// Refines a recovered mesh: the boundary must survive exactly, and a
  /// poor worst angle must not fall.
  void
  check_refinement(const std::string &name, const SurfaceMesh &s, VolumeMesh mesh, const bool oriented)
  {
    const QualityStatistics before = measure_quality(mesh.points, mesh.tets);
    const MeshRefinementReport r = refine_mesh(s, mesh);
    testing::check_recovered_mesh(s, mesh, oriented);
    const QualityStatistics after = measure_quality(mesh.points, mesh.tets);
    BOOST_TEST_MESSAGE(name << ": refined, " << r.refinement.inserted + r.optimization.inserted << " points, dihedral min "
                            << before.dihedral_min << " -> " << after.dihedral_min << ", gamma avg "
                            << before.gamma_avg << " -> " << after.gamma_avg);
    // Below the optimisation's bound (20 degrees) nothing may get worse;
    // above it a radius-edge split may trade some angle (spike-10-4.smesh:
    // 45 -> 24.5 degrees).
    BOOST_TEST(after.dihedral_min >= std::min(before.dihedral_min, OptimizationOptions{}.dihedral_bound));
    BOOST_TEST(!r.refinement.point_limit_reached);
    for (const auto &[model, floor] : refined_dihedral_floor)
      if (model == name)
        BOOST_TEST(after.dihedral_min >= floor);
  }
} // namespace

BOOST_AUTO_TEST_CASE(every_valid_off_model)
{
  const auto models = testing::valid_corpus_models({".off", ".obj", ".stl"});
  // The data must hold every model that must succeed: a model that left
  // tests/data would otherwise stop being tested without a word.
  for (const std::string &name : must_succeed)
    BOOST_TEST((std::find(models.begin(), models.end(), name) != models.end()), name << " is not in the test data");
  unsigned int n_success = 0;
  for (const std::string &name : models)
    BOOST_TEST_CONTEXT(name)
    {
      SurfaceMesh s = read_surface(corpus + "/" + name);
      // The manifest calls these valid solids: the validation must agree
      // (no open edge, no self-intersection), which also tests it.
      const SurfaceValidation validation = validate_surface(s);
      BOOST_TEST(validation.valid(), (validation.errors.empty() ? "" : validation.errors.front().message));
      const BoundaryRecovery r = recover_boundary(s);
      const RecoveryReport &t = r.report;
      BOOST_TEST_MESSAGE(name << ": " << (t.success ? "ok" : "FAILED") << " triangles " << t.input_triangles
                              << " missing edges " << t.missing_edges_after_delaunay << "->"
                              << t.missing_edges_after_flips << " faces " << t.missing_faces_after_delaunay << "->"
                              << t.missing_faces_after_flips << " steiner " << t.steiner_points_on_edges << "+"
                              << t.steiner_points_on_faces << " locked " << t.locked_points << " iterations "
                              << t.suppression_iterations << " remaining " << t.boundary_steiner_points_remaining
                              << " seconds " << t.seconds.at("total"));
      if (t.success)
        {
          ++n_success;
          BOOST_TEST(t.boundary_steiner_points_remaining == 0u);
          testing::check_recovered_mesh(s, r.mesh);
          check_refinement(name, s, r.mesh, true);
        }
      else
        {
          BOOST_TEST(!t.failures.empty());
          BOOST_TEST(r.mesh.tets.empty());
          const bool expected = std::find(must_succeed.begin(), must_succeed.end(), name) != must_succeed.end();
          BOOST_TEST(!expected, name << " recovered before: " << t.failures.front());
        }
    }
  BOOST_TEST_MESSAGE(n_success << " of " << models.size() << " valid OFF, OBJ and STL models recovered");
}

// The TetGen test drafts (slits, spikes, wedges: thin and sharp features,
// polygon facets; closed but not consistently oriented): all must be
// recovered.
BOOST_AUTO_TEST_CASE(tetgen_test_drafts)
{
  unsigned int n = 0;
  for (const std::string &name : testing::corpus_models_with({".smesh"}))
    BOOST_TEST_CONTEXT(name)
    {
      SurfaceMesh s = read_surface(corpus + "/" + name);
      BOOST_TEST_REQUIRE(validate_surface(s).valid());
      RecoveryOptions options;
      options.holes = s.holes;
      const BoundaryRecovery r = recover_boundary(s, options);
      BOOST_TEST_REQUIRE(r.report.success, (r.report.failures.empty() ? "" : r.report.failures.front()));
      testing::check_recovered_mesh(s, r.mesh, false);
      check_refinement(name, s, r.mesh, false);
      ++n;
    }
  BOOST_TEST(n >= 20u);
}

// The comparison of doc/quality.md, at TetGen's -q1.4: helmet.off's worst
// tet was a cap on two boundary faces whose sharp angle (1.05 degrees) lay
// at a boundary edge, where the cap held a sliver of the edge's 137
// degrees.  The cavity opened at that edge takes a point (session 10):
// 2.69 degrees, TetGen 2.25; 1.05 without it.
BOOST_AUTO_TEST_CASE(helmet_cap_at_a_boundary_edge)
{
  const std::string name = "cgal/helmet.off";
  const SurfaceMesh s = read_surface(corpus + "/" + name);
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  VolumeMesh mesh = r.mesh;
  MeshRefinementOptions options;
  options.refinement.radius_edge_bound = 1.4;
  refine_mesh(s, mesh, options);
  testing::check_recovered_mesh(s, mesh);
  const QualityStatistics q = measure_quality(mesh.points, mesh.tets);
  BOOST_TEST_MESSAGE(name << ": dihedral min " << q.dihedral_min);
  BOOST_TEST(q.dihedral_min > 2.25);
}

// A poor tet of three boundary vertices has a free vertex for smoothing to
// move, so a point goes into it only below insertion_bound_free_vertex (5
// degrees by default); a tet of four gets one below the full bound (20).
// Insertion up to the full bound on helmet.off makes more insertions, and
// both meshes keep the boundary (hammer.obj: 25,960 insertions tried with
// the full bound, 8,136 with 5 degrees; doc/quality.md, session 13).
BOOST_AUTO_TEST_CASE(insertion_into_tets_with_a_free_vertex_has_its_own_bound)
{
  const std::string name = "cgal/helmet.off";
  const SurfaceMesh s = read_surface(corpus + "/" + name);
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  std::size_t inserted[2];
  for (const int full : {0, 1})
    {
      VolumeMesh mesh = r.mesh;
      MeshRefinementOptions options;
      options.refinement.radius_edge_bound = 1.4;
      if (full)
        options.optimization.insertion_bound_free_vertex = options.optimization.dihedral_bound;
      inserted[full] = refine_mesh(s, mesh, options).optimization.inserted;
      testing::check_recovered_mesh(s, mesh);
    }
  BOOST_TEST_MESSAGE(name << ": " << inserted[0] << " insertions with the default bound, " << inserted[1]
                          << " up to the full bound");
  BOOST_TEST(OptimizationOptions{}.insertion_bound_free_vertex < OptimizationOptions{}.dihedral_bound);
  BOOST_TEST(inserted[1] > inserted[0]);
}

namespace
{
  /// A retry of the suppression starts from the mesh the first attempt
  /// began with (RetryPoint in recover_boundary.cc), so its outcome is that
  /// of a run whose first attempt has the retry's order (random, the seed
  /// plus the number of attempts before).  @p retried must have retried,
  /// with @p base.
  void
  check_retry_is_a_first_attempt(const SurfaceMesh &s, const BoundaryRecovery &retried, const RecoveryOptions &base)
  {
    BOOST_TEST_REQUIRE(retried.report.success);
    BOOST_TEST_REQUIRE(retried.report.suppression_attempts > 1u);
    RecoveryOptions options = base;
    options.steiner_order = SteinerOrder::random;
    options.random_seed = RecoveryOptions{}.random_seed + (retried.report.suppression_attempts - 1);
    options.suppression_retries = 0;
    const BoundaryRecovery direct = recover_boundary(s, options);
    BOOST_TEST_REQUIRE(direct.report.success);
    BOOST_TEST(direct.report.suppression_attempts == 1u);
    testing::check_recovered_mesh(s, retried.mesh);
    BOOST_TEST((retried.mesh.points == direct.mesh.points));
    BOOST_TEST((retried.mesh.tets == direct.mesh.tets));
    BOOST_TEST((retried.mesh.regions == direct.mesh.regions));
    BOOST_TEST(retried.report.suppression_iterations == direct.report.suppression_iterations);
    BOOST_TEST(retried.report.locked_points == direct.report.locked_points);
  }

  /// Appends @p b to @p a, scaled to @p scale times a's size and put beside it along x.
  void
  append_beside(SurfaceMesh &a, const SurfaceMesh &b, const double scale)
  {
    Point3 lo = a.points.front(), hi = lo, blo = b.points.front(), bhi = blo;
    for (const Point3 &p : a.points)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    for (const Point3 &p : b.points)
      for (int d = 0; d < 3; ++d)
        blo[d] = std::min(blo[d], p[d]), bhi[d] = std::max(bhi[d], p[d]);
    double size = 0, bsize = 0;
    for (int d = 0; d < 3; ++d)
      size = std::max(size, hi[d] - lo[d]), bsize = std::max(bsize, bhi[d] - blo[d]);
    const double k = scale * size / bsize;
    const VertexId base = static_cast<VertexId>(a.points.size());
    for (const Point3 &p : b.points)
      a.points.push_back(
        {(p[0] - blo[0]) * k + hi[0] + size, (p[1] - blo[1]) * k + lo[1], (p[2] - blo[2]) * k + lo[2]});
    for (const auto &t : b.triangles)
      a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    a.tags.resize(a.triangles.size(), 0);
  }

  /// The planar route without its plane flips: anchor.off then needs
  /// retries (with them it needs none; joint.off, which needed them with
  /// the paper's Step 4 until session 24, no longer does).
  RecoveryOptions
  without_plane_flips()
  {
    RecoveryOptions options;
    options.plane_flips = false;
    return options;
  }

  /// The paper's route alone.
  RecoveryOptions
  paper_route()
  {
    RecoveryOptions options;
    options.planar_patches = PlanarPatches::never;
    return options;
  }
} // namespace

// anchor.off takes three attempts without plane flips.  Its failed
// attempts work on most of its mesh: the journal is traded for a copy
// before the first retry.
BOOST_AUTO_TEST_CASE(a_retry_gives_the_mesh_of_a_first_attempt_in_its_order)
{
  const SurfaceMesh s = read_surface(corpus + "/cgal/anchor.off");
  const BoundaryRecovery retried = recover_boundary(s, without_plane_flips());
  check_retry_is_a_first_attempt(s, retried, without_plane_flips());
  BOOST_TEST(retried.report.retries_from_copy == retried.report.suppression_attempts - 1);
  BOOST_TEST(retried.report.retries_from_journal == 0u);
}

// The other way back for a retry: anchor.off beside two shells that need
// no Steiner point (knot1.off, am.off) makes the mesh large and anchor's
// failed attempts a small part of it, so that retries roll the journal back
// instead of trading it for a copy.  In the paper's route it takes four
// attempts, two of them from the journal (the other from a copy, traded
// during an attempt that changed more).
BOOST_AUTO_TEST_CASE(a_retry_by_the_journal_gives_the_mesh_of_a_first_attempt_in_its_order)
{
  SurfaceMesh s = read_surface(corpus + "/cgal/anchor.off");
  append_beside(s, read_surface(corpus + "/cgal/knot1.off"), 1.0);
  append_beside(s, read_surface(corpus + "/cgal/am.off"), 0.5);
  BOOST_TEST_REQUIRE(validate_surface(s).valid());
  const BoundaryRecovery retried = recover_boundary(s, paper_route());
  BOOST_TEST_REQUIRE(retried.report.suppression_attempts > 1u);
  BOOST_TEST(retried.report.retries_from_journal > 0u);
  BOOST_TEST(retried.report.retries_from_journal + retried.report.retries_from_copy ==
             retried.report.suppression_attempts - 1);
  check_retry_is_a_first_attempt(s, retried, paper_route());
}
