#include <intact/mesh/constraints.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/find_missing_constraints.h>

#include <algorithm>
#include <unordered_map>

namespace intact
{
  /*
   * One pass over the tets instead of a star search per input edge and
   * triangle: every tet looks its six edges and four faces up in hash
   * tables of the input's.  A constrained edge is marked on every tet
   * around it, and a face on both sides, simply because the pass visits
   * all of them.
   */
  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface, const bool mark)
  {
    MissingConstraints result;
    result.n_triangles = surface.triangles.size();
    std::unordered_map<std::uint64_t, std::uint32_t> edges;
    std::unordered_map<FaceKey, std::uint32_t, FaceKeyHash> faces;
    std::vector<std::array<VertexId, 2>> edge_list;
    edges.reserve(3 * surface.triangles.size());
    faces.reserve(surface.triangles.size());
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        faces.emplace(make_face_key(t[0], t[1], t[2]), k);
        for (unsigned int i = 0; i < 3; ++i)
          if (edges.emplace(make_edge_key(t[i], t[(i + 1) % 3]), static_cast<std::uint32_t>(edge_list.size())).second)
            edge_list.push_back({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
      }
    result.n_edges = edge_list.size();
    std::vector<char> edge_present(edge_list.size(), 0), face_present(surface.triangles.size(), 0);
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      {
        if (mesh.is_deleted(t))
          continue;
        const VertexId *v = mesh.vertices(t);
        std::uint16_t flags = mesh.flags(t);
        unsigned int input_edges = 0; // bit e: edge e of t is an input edge
        for (unsigned int e = 0; e < 6; ++e)
          {
            const VertexId a = v[tet_numbering::edge_vertex[e][0]], b = v[tet_numbering::edge_vertex[e][1]];
            if (a == infinite_vertex || b == infinite_vertex)
              continue;
            const auto it = edges.find(make_edge_key(a, b));
            if (it == edges.end())
              continue;
            edge_present[it->second] = 1;
            input_edges |= 1u << e;
            flags |= mark ? std::uint16_t(TetMesh::constrained_edge_0 << e) : 0;
          }
        // Only a face whose three edges are input edges can be an input
        // triangle: most tets need no face lookup at all.
        constexpr unsigned int face_edges[4] = {(1u << 3) | (1u << 4) | (1u << 5), (1u << 1) | (1u << 2) | (1u << 5),
                                                (1u << 0) | (1u << 2) | (1u << 4), (1u << 0) | (1u << 1) | (1u << 3)};
        for (unsigned int f = 0; f < 4; ++f)
          {
            if ((input_edges & face_edges[f]) != face_edges[f])
              continue;
            const auto &fv = tet_numbering::face_vertex[f];
            const VertexId a = v[fv[0]], b = v[fv[1]], c = v[fv[2]];
            if (a == infinite_vertex || b == infinite_vertex || c == infinite_vertex)
              continue;
            const auto it = faces.find(make_face_key(a, b, c));
            if (it == faces.end())
              continue;
            face_present[it->second] = 1;
            flags |= mark ? std::uint16_t(TetMesh::constrained_face_0 << f) : 0;
          }
        mesh.set_flags(t, flags);
      }
    for (std::size_t i = 0; i < edge_list.size(); ++i)
      if (!edge_present[i])
        result.missing_edges.push_back(edge_list[i]);
    std::sort(result.missing_edges.begin(), result.missing_edges.end());
    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        if (!face_present[faces.at(make_face_key(t[0], t[1], t[2]))]) // a repeated triangle shares its first's
          result.missing_triangles.push_back(k);
      }
    return result;
  }
} // namespace intact
