#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_segment.h>

namespace intact
{
  SegmentRecovery
  recover_segment(TetMesh &mesh, const VertexId u, const VertexId v, InsertWorkspace &workspace,
                  const unsigned int max_steiner, const bool flip_eligibility)
  {
    SegmentRecovery result;
    result.chain = {u, v};
    const bool respected = workspace.respect_constraints;
    workspace.respect_constraints = true;
    unsigned int n_steiner = 0;
    for (std::size_t i = 0; i + 1 < result.chain.size();)
      {
        const VertexId a = result.chain[i], b = result.chain[i + 1];
        const EdgeRecovery r = recover_edge_by_flips(mesh, a, b, 200, 0, flip_eligibility);
        result.n_flips += r.n_flips;
        if (r.status == EdgeRecovery::Status::recovered)
          {
            ++i;
            continue;
          }
        if (r.status == EdgeRecovery::Status::blocked)
          {
            result.reason = "piece " + std::to_string(a) + "-" + std::to_string(b) + ": " + r.reason;
            break;
          }
        if (n_steiner == max_steiner)
          {
            result.reason = "more than " + std::to_string(max_steiner) + " Steiner points on one edge";
            break;
          }
        // The midpoint, else points beside it: a midpoint can fall exactly
        // on a plane of the mesh (inputs built on coordinate planes), where
        // a constraint may stop its cavity.
        const Point3 pa = mesh.point(a), pb = mesh.point(b);
        const VertexId s = mesh.add_vertex(pa);
        InsertResult in{InsertResult::Status::rejected};
        for (const double t : {0.5, 0.45, 0.55, 0.4, 0.6, 0.3, 0.7})
          {
            mesh.set_point(s, {pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2])});
            in = insert_point(mesh, s, mesh.vertex_tet(a), workspace);
            if (in.status == InsertResult::Status::inserted)
              break;
          }
        if (in.status != InsertResult::Status::inserted)
          {
            result.reason = "no point of " + std::to_string(a) + "-" + std::to_string(b) +
                            " between 3/10 and 7/10 can be inserted without breaking a constraint";
            break; // vertex s stays unused
          }
        ++n_steiner;
        result.chain.insert(result.chain.begin() + std::ptrdiff_t(i) + 1, s);
      }
    workspace.respect_constraints = respected;
    result.recovered = result.reason.empty();
    return result;
  }
} // namespace intact
