#include <intact/mesh/constraints.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/find_missing_constraints.h>
#include <intact/recovery/triangle_index.h>

#include <algorithm>
#include <cstdint>

namespace intact
{
  namespace
  {
    /**
     * The input's edges and triangles by their smallest vertex, in sorted
     * runs (compressed rows): a lookup is a short scan of one vertex's run,
     * where hash tables cost a cache miss each (this runs for every edge of
     * every tet, twice per recovery).
     */
    struct InputIndex
    {
      std::vector<std::uint32_t> edge_start;
      /// The input edges, sorted (smaller vertex first): the rows of edge_start.
      std::vector<std::array<VertexId, 2>> edge_list;
      TriangleIndex faces;

      /// With @p sorted_edges null, the edges are collected and sorted here.
      InputIndex(const SurfaceMesh &surface, const std::vector<std::array<VertexId, 2>> *sorted_edges)
        : faces(surface)
      {
        const std::size_t n = surface.points.size();
        std::vector<std::array<VertexId, 2>> &edges = edge_list;
        if (sorted_edges)
          edges = *sorted_edges;
        else
          {
            edges.reserve(3 * surface.triangles.size());
            for (const auto &t : surface.triangles)
              for (unsigned int i = 0; i < 3; ++i)
                edges.push_back({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
            std::sort(edges.begin(), edges.end());
            edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
          }
        edge_start.assign(n + 1, 0);
        for (const auto &e : edges)
          ++edge_start[e[0] + 1];
        for (std::size_t v = 0; v < n; ++v)
          edge_start[v + 1] += edge_start[v];
      }

      /// The index of input edge a-b in edge_list, or -1.
      std::int64_t
      edge(VertexId a, VertexId b) const
      {
        if (a > b)
          std::swap(a, b);
        if (b >= edge_start.size() - 1)
          return -1;
        for (std::uint32_t i = edge_start[a]; i < edge_start[a + 1]; ++i)
          if (edge_list[i][1] == b)
            return i;
        return -1;
      }

      /// The input triangle with these sorted vertices (its first copy), or -1.
      std::int64_t
      face(const FaceKey &k) const
      {
        return faces.find(k);
      }
    };

    /*
     * One pass over the tets instead of a star search per input edge and
     * triangle: every tet looks its six edges and four faces up in the
     * input's index.  A constrained edge is marked on every tet around it,
     * and a face on both sides, simply because the pass visits all of them.
     */
    MissingConstraints
    find_missing(TetMesh &mesh, const SurfaceMesh &surface, const InputIndex &index, const bool mark)
    {
      MissingConstraints result;
      result.n_triangles = surface.triangles.size();
      const auto &edge_list = index.edge_list;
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
              const std::int64_t i = index.edge(a, b);
              if (i < 0)
                continue;
              edge_present[i] = 1;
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
              const std::int64_t k = index.face(make_face_key(v[fv[0]], v[fv[1]], v[fv[2]]));
              if (k < 0)
                continue;
              face_present[k] = 1;
              flags |= mark ? std::uint16_t(TetMesh::constrained_face_0 << f) : 0;
            }
          mesh.set_flags(t, flags);
        }
      for (std::size_t i = 0; i < edge_list.size(); ++i)
        if (!edge_present[i])
          result.missing_edges.push_back(edge_list[i]);
      for (std::size_t k = 0; k < surface.triangles.size(); ++k)
        {
          const auto &t = surface.triangles[k];
          if (!face_present[index.face(make_face_key(t[0], t[1], t[2]))]) // a repeated triangle shares its first's
            result.missing_triangles.push_back(k);
        }
      return result;
    }
  } // namespace

  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface, const bool mark)
  {
    return find_missing(mesh, surface, InputIndex(surface, nullptr), mark);
  }

  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface,
                           const std::vector<std::array<VertexId, 2>> &sorted_edges, const bool mark)
  {
    return find_missing(mesh, surface, InputIndex(surface, &sorted_edges), mark);
  }
} // namespace intact
