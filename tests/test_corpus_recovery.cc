// Algorithm 1 on every valid OFF, OBJ and STL model of the shared corpus
// (../shared/corpus/MANIFEST.tsv, valid_solid == yes).  A success must
// keep every property (tests/mesh_properties.h); a failure must be honest:
// reasons given, no mesh returned.  The models that succeed today are a
// floor: losing one is a regression.  Prints the paper's Table 2 per model.
#define BOOST_TEST_MODULE corpus_recovery
#include <intact/io/read_obj.h>
#include <intact/io/validate_surface.h>
#include <intact/recovery/recover_boundary.h>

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
    // hammer.obj left the list when relocations had to keep gamma >= 1e-10:
    // its "success" had a Steiner point 1e-16 off the boundary.
    "odedstein/nefertiti-lowres.obj", "cgal/rotor.off", "cgal/anchor_dense.off", "cgal/sphere.stl", "cgal/pipe.off"};
} // namespace

BOOST_AUTO_TEST_CASE(every_valid_off_model)
{
  const auto models = testing::valid_corpus_models({".off", ".obj", ".stl"});
  BOOST_TEST_REQUIRE(models.size() >= must_succeed.size());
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
      ++n;
    }
  BOOST_TEST(n >= 20u);
}
