// The optimisation (paper Step 8) never lowers the worst dihedral angle:
// every step judges its change by the worst angle of what it replaces, so
// the mesh after k + 1 rounds is at least as good as after k.  Until
// session 19 the collapse of trapped points judged by gamma alone, and
// spool.off's worst angle fell from 2.145 to 1.814 degrees in round 4
// (doc/quality.md).  On corpus models whose meshes have trapped points;
// the whole optimisation, its extra rounds and its last step on the worst
// tets included, must end at least as high as the plain rounds, with the
// boundary intact, and so must the extra rounds alone.
#define BOOST_TEST_MODULE corpus_optimization
#include <intact/geometry/mesh_quality.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/validate_surface.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include "corpus_manifest.h"
#include "mesh_properties.h"

#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

using namespace intact;

namespace
{
  const std::vector<std::string> models = {"cgal/spool.off", "cgal/helmet.off", "cgal/part.off", "cgal/dragknob.off"};

  /// The mesh's worst dihedral angle after refinement and @p rounds plain rounds (no extra rounds, no last step).
  double
  worst_after_rounds(const SurfaceMesh &s, const VolumeMesh &recovered, const unsigned int rounds)
  {
    VolumeMesh m = recovered;
    MeshRefinementOptions o;
    o.refinement.radius_edge_bound = 1.4;
    o.optimization.rounds = rounds;
    o.optimization.extra_rounds = 0;
    o.optimization.worst_tet_changes = 0;
    o.optimization.polish = false;
    refine_mesh(s, m, o);
    return measure_quality(m.points, m.tets).dihedral_min;
  }
} // namespace

BOOST_DATA_TEST_CASE(each_round_keeps_or_raises_the_worst_angle, boost::unit_test::data::make(models), model)
{
  SurfaceMesh s = read_surface(testing::corpus + "/" + model);
  validate_surface(s);
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  double previous = 0;
  std::ostringstream angles;
  for (unsigned int rounds = 1; rounds <= 6; ++rounds)
    {
      const double worst = worst_after_rounds(s, r.mesh, rounds);
      angles << " " << worst;
      BOOST_TEST(worst >= previous, model << ": " << rounds << " rounds give " << worst << " degrees, "
                                          << rounds - 1 << " gave " << previous);
      previous = worst;
    }
  // No extra rounds, the defaults (four extra rounds while the worst angle
  // rises, on the tets below three times it), and eight, each after the
  // default number of plain rounds.
  const double plain_rounds = worst_after_rounds(s, r.mesh, OptimizationOptions{}.rounds);
  for (const unsigned int extra : {0u, 4u, 8u})
    {
      VolumeMesh m = r.mesh;
      MeshRefinementOptions o;
      o.refinement.radius_edge_bound = 1.4;
      o.optimization.extra_rounds = extra;
      const MeshRefinementReport report = refine_mesh(s, m, o);
      const double full = measure_quality(m.points, m.tets).dihedral_min;
      BOOST_TEST_MESSAGE(model << ": worst angle after 1 to 6 rounds" << angles.str() << "; with everything and "
                               << extra << " extra rounds " << full << " (" << report.optimization.rounds
                               << " rounds, " << report.optimization.worst_climbed << " climbs, "
                               << report.optimization.worst_inserted << " points at the end)");
      BOOST_TEST(full >= plain_rounds);
      testing::check_recovered_mesh(s, m);
      // The extra rounds alone, without the last step, keep or raise what
      // the regular rounds left: they only look at fewer tets.
      VolumeMesh rounds_only = r.mesh;
      o.optimization.worst_tet_changes = 0;
      o.optimization.polish = false;
      refine_mesh(s, rounds_only, o);
      const double after_rounds = measure_quality(rounds_only.points, rounds_only.tets).dihedral_min;
      BOOST_TEST(after_rounds >= plain_rounds);
    }
}
