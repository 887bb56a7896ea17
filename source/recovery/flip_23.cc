#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/relink_cavity.h>

namespace intact
{
  Flip23Result
  flip_23(TetMesh &mesh, const FaceRef face, const bool mesh_may_be_folded)
  {
    const TetId t0 = tet_of(face), t1 = tet_of(mesh.opposite(face));
    if (mesh.is_ghost(t0) || mesh.is_ghost(t1))
      return {FlipStatus::ghost};
    if (is_face_constrained(mesh, face))
      return {FlipStatus::constrained};
    const unsigned int f0 = face_of(face);
    const auto &fv = tet_numbering::face_vertex[f0];
    // (a, b, c) with d = apex of t0 on its positive side, e beyond it.
    const VertexId a = mesh.vertex(t0, fv[0]), b = mesh.vertex(t0, fv[1]), c = mesh.vertex(t0, fv[2]);
    const VertexId d = mesh.vertex(t0, f0), e = mesh.vertex(t1, face_of(mesh.opposite(face)));
    // Tet (a, b, c, d) is positive when d is on the positive side of (a, b, c);
    // each new tet is it with one of a, b, c replaced by e.
    const std::array<std::array<VertexId, 4>, 3> fresh = {{{e, b, c, d}, {a, e, c, d}, {a, b, e, d}}};
    for (const auto &v : fresh)
      if (orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) <= 0)
        return {FlipStatus::not_convex};
    // In an embedded mesh edge d-e cannot exist already and the new tets
    // fill the two old ones exactly; next to the flat tets of a suppressed
    // Steiner point (§4) neither is certain, so both are checked there.
    std::vector<TetId> scratch;
    if (mesh_may_be_folded && find_edge_tet(mesh, d, e, scratch) != invalid_tet)
      return {FlipStatus::wrong_configuration};

    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, {t0, t1}, outside, faces, edges);
    if (mesh_may_be_folded && !cavity_pairs_up(mesh, {fresh.begin(), fresh.end()}, outside))
      return {FlipStatus::wrong_configuration};
    Flip23Result result{FlipStatus::done};
    result.tets = {t0, t1, invalid_tet};
    for (unsigned int i = 0; i < 2; ++i)
      {
        mesh.set_vertices(result.tets[i], fresh[i]);
        mesh.set_flags(result.tets[i], 0);
      }
    result.tets[2] = mesh.create_tet(fresh[2][0], fresh[2][1], fresh[2][2], fresh[2][3]);
    relink_cavity(mesh, {result.tets.begin(), result.tets.end()}, outside, faces, edges);
    return result;
  }
} // namespace intact
