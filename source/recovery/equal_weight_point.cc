#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/equal_weight_point.h>
#include <intact/recovery/split_face.h>
#include <intact/recovery/suppression_order.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    /// A constrained face of the star of s[0] whose three vertices are all in @p s.
    bool
    subface_of_three(TetMesh &mesh, const std::vector<VertexId> &s, std::array<VertexId, 3> &face,
                     std::vector<TetId> &scratch)
    {
      scratch.clear();
      collect_vertex_star(mesh, s[0], scratch);
      for (const TetId t : scratch)
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (!is_face_constrained(mesh, make_face(t, f)))
              continue;
            unsigned int n = 0;
            for (const unsigned int i : tet_numbering::face_vertex[f])
              {
                const VertexId v = mesh.vertex(t, i);
                if (std::find(s.begin(), s.end(), v) == s.end())
                  break;
                face[n++] = v;
              }
            if (n == 3)
              return true;
          }
      return false;
    }
  } // namespace

  VertexId
  add_equal_weight_point(TetMesh &mesh, BoundaryConstraints &bc, std::vector<int> &tet_region, const std::uint32_t facet,
                         std::vector<TetId> &scratch)
  {
    const std::vector<VertexId> s = bc.facet_steiner[facet];
    if (s.size() != 3 && s.size() != 4)
      return invalid_vertex;
    const unsigned int w = steiner_weight(mesh, bc, facet, s[0], scratch);
    for (const VertexId x : s)
      if (steiner_weight(mesh, bc, facet, x, scratch) != w)
        return invalid_vertex;
    std::array<VertexId, 3> face{};
    if (!subface_of_three(mesh, s, face, scratch))
      return invalid_vertex;
    const FaceRef r = find_face(mesh, face[0], face[1], face[2], scratch);
    const TetId sides[2] = {tet_of(r), tet_of(mesh.neighbor(tet_of(r), face_of(r)))};
    const int regions[2] = {sides[0] < tet_region.size() ? tet_region[sides[0]] : 0,
                            sides[1] < tet_region.size() ? tet_region[sides[1]] : 0};
    Point3 p{0, 0, 0};
    for (const VertexId v : face)
      for (int d = 0; d < 3; ++d)
        p[d] += mesh.point(v)[d] / 3;
    const VertexId extra = mesh.add_vertex(p);
    const std::vector<TetId> made = split_face(mesh, face[0], face[1], face[2], extra);
    if (made.empty())
      return invalid_vertex; // the vertex stays unused (vertex_tet() == invalid_tet)
    if (tet_region.size() < mesh.n_tet_slots())
      tet_region.resize(mesh.n_tet_slots(), 0);
    for (std::size_t i = 0; i < made.size(); ++i)
      tet_region[made[i]] = regions[i / 3];
    bc.subfaces.erase(make_face_key(face[0], face[1], face[2]));
    for (const FaceKey k : {make_face_key(extra, face[1], face[2]), make_face_key(face[0], extra, face[2]),
                            make_face_key(face[0], face[1], extra)})
      bc.subfaces[k] = facet;
    bc.add_steiner(extra, SteinerKind::extra, facet);
    bc.facet_steiner[facet].push_back(extra);
    return extra;
  }
} // namespace intact
