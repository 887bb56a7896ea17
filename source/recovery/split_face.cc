#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/split_face.h>

#include <algorithm>

namespace intact
{
  std::vector<TetId>
  split_face(TetMesh &mesh, const VertexId a, const VertexId b, const VertexId c, const VertexId s)
  {
    std::vector<TetId> scratch;
    const FaceRef r = find_face(mesh, a, b, c, scratch);
    if (r == invalid_face)
      return {};
    const bool constrained = is_face_constrained(mesh, r);
    const std::vector<TetId> two = {tet_of(r), tet_of(mesh.neighbor(tet_of(r), face_of(r)))};
    std::vector<std::array<VertexId, 4>> fresh;
    for (const TetId u : two)
      for (const VertexId replaced : {a, b, c})
        {
          auto v = mesh.tet(u);
          v[mesh.local_index(u, replaced)] = s;
          if (!mesh.is_ghost(u) && orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) <= 0)
            return {};
          fresh.push_back(v);
        }
    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, two, outside, faces, edges);
    if (!cavity_pairs_up(mesh, fresh, outside))
      return {};
    if (constrained)
      {
        const FaceKey old = make_face_key(a, b, c);
        faces.erase(std::remove(faces.begin(), faces.end(), old), faces.end());
        for (const FaceKey k : {make_face_key(s, b, c), make_face_key(a, s, c), make_face_key(a, b, s)})
          faces.push_back(k);
      }
    return replace_cavity(mesh, two, fresh, outside, faces, edges, false);
  }
} // namespace intact
