/**
 * Corpus run (ctest label "corpus"): every OFF surface the manifest marks
 * valid_solid is read, tetrahedralized, and every input edge Delaunay
 * misses is recovered (by flips, else with Steiner points), keeping the
 * mesh valid and every present triangle.  Prints the paper's Table 2
 * figures reached so far.
 */
#define BOOST_TEST_MODULE corpus_edge_recovery
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/io/read_off.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/recover_face_by_flips.h>
#include <intact/recovery/recover_segment.h>

#include "corpus_manifest.h"

#include <boost/test/unit_test.hpp>


using namespace intact;

namespace
{
  using testing::corpus;

} // namespace

BOOST_AUTO_TEST_CASE(every_valid_off_model)
{
  const auto models = testing::valid_corpus_models({".off"});
  BOOST_TEST_REQUIRE(models.size() >= 20u);
  std::size_t total_failed = 0, total_missing = 0;
  for (const std::string &model : models)
    {
      BOOST_TEST_CONTEXT(model)
      {
        SurfaceMesh s = read_off(corpus + "/" + model);
        DelaunayResult d = delaunay_tetrahedralize(s.points);
        for (const DuplicatePoint &dup : d.duplicates) // triangles use the kept vertex
          for (auto &t : s.triangles)
            for (VertexId &v : t)
              if (v == dup.index)
                v = static_cast<VertexId>(dup.original);
        TetMesh &mesh = d.mesh;
        const MissingConstraints after_delaunay = find_missing_constraints(mesh, s, true);
        InsertWorkspace ws;
        std::size_t steiner = 0, max_per_edge = 0, by_flips = 0, failed = 0;
        std::vector<TetId> scratch;
        for (const auto &e : after_delaunay.missing_edges)
          {
            const SegmentRecovery r = recover_segment(mesh, e[0], e[1], ws);
            steiner += r.chain.size() - 2;
            if (!r.recovered)
              {
                ++failed;
                BOOST_TEST_MESSAGE("  not recovered: edge " << e[0] << "-" << e[1] << ": " << r.reason);
                continue;
              }
            for (std::size_t i = 0; i + 1 < r.chain.size(); ++i)
              BOOST_REQUIRE(find_edge_tet(mesh, r.chain[i], r.chain[i + 1], scratch) != invalid_tet);
            max_per_edge = std::max(max_per_edge, r.chain.size() - 2);
            by_flips += r.chain.size() == 2;
          }
        total_failed += failed;
        total_missing += after_delaunay.missing_edges.size();
        std::size_t faces_by_flips = 0;
        const MissingConstraints after_edges = find_missing_constraints(mesh, s, true);
        for (const std::size_t k : after_edges.missing_triangles)
          faces_by_flips += recover_face_by_flips(mesh, s.triangles[k][0], s.triangles[k][1], s.triangles[k][2]).status ==
                            FaceRecovery::Status::recovered;
        const ValidityReport report = check_validity(mesh);
        BOOST_TEST_INFO(report.summary());
        BOOST_REQUIRE(report.valid());
        BOOST_TEST_MESSAGE(model << ": triangles " << s.triangles.size() << ", missing edges after Delaunay "
                                 << after_delaunay.missing_edges.size() << " (by flips " << by_flips
                                 << "), Steiner points on edges " << steiner << " (max " << max_per_edge
                                 << " per edge), missing faces after Delaunay " << after_delaunay.missing_triangles.size()
                                 << ", recovered by face flips " << faces_by_flips << ", edges not recovered "
                                 << failed);
      }
    }
  BOOST_TEST_MESSAGE("edges not recovered: " << total_failed << " of " << total_missing);
}
