#include <intact/base/exceptions.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/constraints.h>
#include <intact/refinement/domain_mesh.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace intact
{
  namespace
  {
    double
    distance(const Point3 &p, const Point3 &q)
    {
      return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    }

    /**
     * The input edges and triangles by their smallest vertex, in compressed
     * rows: make_domain_mesh() asks for every face and edge of every tet
     * whether it is an input one, and hash lookups were most of its time
     * (2% of a whole run on boot.obj).  A row holds a few entries.
     */
    class InputSimplices
    {
    public:
      explicit InputSimplices(const SurfaceMesh &surface)
      {
        const std::size_t n = surface.points.size();
        std::vector<std::pair<VertexId, VertexId>> edges;
        std::vector<std::pair<FaceKey, std::uint32_t>> keyed;
        for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
          {
            const auto &t = surface.triangles[k];
            keyed.push_back({make_face_key(t[0], t[1], t[2]), k});
            for (int i = 0; i < 3; ++i)
              edges.push_back(std::minmax(t[i], t[(i + 1) % 3]));
          }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        edge_start_.assign(n + 1, 0);
        for (const auto &e : edges)
          ++edge_start_[e.first + 1];
        for (std::size_t v = 0; v < n; ++v)
          edge_start_[v + 1] += edge_start_[v];
        for (const auto &e : edges)
          edge_other_.push_back(e.second);
        // Distinct triangles, each at its first occurrence, in input order.
        std::sort(keyed.begin(), keyed.end());
        const auto same_key = [](const auto &a, const auto &b) { return a.first == b.first; };
        keyed.erase(std::unique(keyed.begin(), keyed.end(), same_key), keyed.end());
        std::sort(keyed.begin(), keyed.end(), [](const auto &a, const auto &b) { return a.second < b.second; });
        face_start_.assign(n + 1, 0);
        for (const auto &[key, k] : keyed)
          {
            unique_.push_back(key);
            ++face_start_[key[0] + 1];
          }
        for (std::size_t v = 0; v < n; ++v)
          face_start_[v + 1] += face_start_[v];
        face_entries_.resize(keyed.size());
        std::vector<std::size_t> next(face_start_.begin(), face_start_.end() - 1);
        for (std::uint32_t s = 0; s < unique_.size(); ++s)
          face_entries_[next[unique_[s][0]]++] = {{unique_[s][1], unique_[s][2]}, s};
      }

      /// The index in unique_faces() of face @p key (sorted), or -1.
      long
      face(const FaceKey &key) const
      {
        if (key[0] + 1 >= face_start_.size())
          return -1;
        for (std::size_t i = face_start_[key[0]]; i < face_start_[key[0] + 1]; ++i)
          if (face_entries_[i].other == std::array<VertexId, 2>{key[1], key[2]})
            return face_entries_[i].index;
        return -1;
      }

      /// The entry of input edge a-b, or -1.
      long
      edge(VertexId a, VertexId b) const
      {
        if (a > b)
          std::swap(a, b);
        if (std::size_t(a) + 1 >= edge_start_.size())
          return -1;
        const auto first = edge_other_.begin() + edge_start_[a], last = edge_other_.begin() + edge_start_[a + 1];
        const auto it = std::lower_bound(first, last, b);
        return it != last && *it == b ? it - edge_other_.begin() : -1;
      }

      /// The number of input edges; edge() answers in [0, n_edges()).
      std::size_t
      n_edges() const
      {
        return edge_other_.size();
      }

      /// The distinct input triangles, sorted keys, in input order.
      const std::vector<FaceKey> &
      unique_faces() const
      {
        return unique_;
      }

    private:
      struct FaceEntry
      {
        std::array<VertexId, 2> other;
        std::uint32_t index;
      };

      std::vector<std::size_t> edge_start_, face_start_;
      std::vector<VertexId> edge_other_;
      std::vector<FaceEntry> face_entries_;
      std::vector<FaceKey> unique_;
    };

    /// Mean incident input edge length at input vertices, mean incident mesh edge elsewhere.
    std::vector<double>
    vertex_sizes(const SurfaceMesh &surface, const VolumeMesh &volume, const InputSimplices &input)
    {
      std::vector<double> sum(volume.points.size(), 0.0);
      std::vector<unsigned int> count(volume.points.size(), 0);
      // Each edge once, in the order first met: input edges by the table,
      // edges at interior points (few, and never input edges) by a set.
      std::vector<char> input_seen(input.n_edges(), 0);
      std::unordered_set<std::uint64_t> seen;
      const auto add = [&](const VertexId a, const VertexId b) {
        const double l = distance(volume.points[a], volume.points[b]);
        for (const VertexId v : {a, b})
          {
            sum[v] += l;
            ++count[v];
          }
      };
      for (const auto &t : surface.triangles)
        for (int i = 0; i < 3; ++i)
          if (char &done = input_seen[input.edge(t[i], t[(i + 1) % 3])]; !done)
            {
              done = 1;
              add(t[i], t[(i + 1) % 3]);
            }
      const std::size_t n_fixed = surface.points.size();
      for (const auto &t : volume.tets)
        for (const auto &e : tet_numbering::edge_vertex)
          if ((t[e[0]] >= n_fixed || t[e[1]] >= n_fixed) && seen.insert(make_edge_key(t[e[0]], t[e[1]])).second)
            add(t[e[0]], t[e[1]]);
      std::vector<double> size(volume.points.size(), 0.0);
      for (std::size_t v = 0; v < size.size(); ++v)
        size[v] = count[v] ? sum[v] / count[v] : 0.0;
      return size;
    }
  } // namespace

  unsigned int
  face_side(const TetMesh &mesh, const TetId t, const unsigned int f)
  {
    const auto &fv = tet_numbering::face_vertex[f];
    const VertexId a = mesh.vertex(t, fv[0]), b = mesh.vertex(t, fv[1]), c = mesh.vertex(t, fv[2]);
    // The face seen from t's side in face_vertex order; the sorted order is
    // an even or odd permutation of it.  The apex is on the positive side
    // of (a, b, c), so an even permutation puts t on the sorted key's
    // positive side.
    const unsigned int inversions = (a > b) + (a > c) + (b > c);
    return inversions % 2;
  }

  DomainMesh
  make_domain_mesh(const SurfaceMesh &surface, const VolumeMesh &volume)
  {
    DomainMesh domain;
    domain.mesh = build_from_tets(volume.points, volume.tets);
    domain.n_fixed = static_cast<VertexId>(surface.points.size());
    domain.n_recovered = static_cast<VertexId>(volume.points.size());
    InputSimplices input(surface);
    domain.vertex_size = vertex_sizes(surface, volume, input);
    std::vector<std::array<int, 2>> regions(input.unique_faces().size(), {-1, -1});
    TetMesh &mesh = domain.mesh;
    // build_from_tets() keeps the tets in list order, so slot t is volume.tets[t].
    for (TetId t = 0; t < volume.tets.size(); ++t)
      {
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &fv = tet_numbering::face_vertex[f];
            const FaceKey key = make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]));
            const long k = key[2] < domain.n_fixed ? input.face(key) : -1;
            if (k < 0)
              {
                if (mesh.is_ghost(tet_of(mesh.neighbor(t, f))))
                  throw Error("tet " + std::to_string(t) + " has a boundary face (" + std::to_string(key[0]) +
                                  ", " + std::to_string(key[1]) + ", " + std::to_string(key[2]) +
                                  ") that is no input triangle");
                continue;
              }
            regions[k][face_side(mesh, t, f)] = volume.regions[t];
            set_face_constrained(mesh, make_face(t, f));
          }
        std::uint16_t flags = mesh.flags(t);
        for (unsigned int e = 0; e < 6; ++e)
          {
            const VertexId a = mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                           b = mesh.vertex(t, tet_numbering::edge_vertex[e][1]);
            if (a < domain.n_fixed && b < domain.n_fixed && input.edge(a, b) >= 0)
              flags |= TetMesh::constrained_edge_0 << e;
          }
        mesh.set_flags(t, flags);
      }
    // Inserted in the order of the input triangles, as before the table:
    // the map's layout, and so any walk over it, is unchanged.
    for (std::size_t k = 0; k < regions.size(); ++k)
      domain.face_regions.emplace(input.unique_faces()[k], regions[k]);
    return domain;
  }

  VolumeMesh
  extract_volume_mesh(const DomainMesh &domain)
  {
    const TetMesh &mesh = domain.mesh;
    VolumeMesh out;
    std::vector<VertexId> id(mesh.n_vertices(), invalid_vertex);
    for (VertexId v = 0; v < mesh.n_vertices(); ++v)
      if (v < domain.n_fixed || mesh.vertex_tet(v) != invalid_tet)
        {
          id[v] = static_cast<VertexId>(out.points.size());
          out.points.push_back(mesh.point(v));
        }
    // Regions: each component of tets joined by unconstrained faces takes
    // the region remembered on the inner side of its first constrained face.
    std::vector<int> region(mesh.n_tet_slots(), -2);
    std::vector<TetId> stack, component;
    for (TetId seed = 0; seed < mesh.n_tet_slots(); ++seed)
      {
        if (mesh.is_deleted(seed) || mesh.is_ghost(seed) || region[seed] != -2)
          continue;
        int found = -1;
        component.clear();
        stack.assign(1, seed);
        region[seed] = -1;
        while (!stack.empty())
          {
            const TetId t = stack.back();
            stack.pop_back();
            component.push_back(t);
            for (unsigned int f = 0; f < 4; ++f)
              {
                if (is_face_constrained(mesh, make_face(t, f)))
                  {
                    if (found < 0)
                      {
                        const auto &fv = tet_numbering::face_vertex[f];
                        const auto it = domain.face_regions.find(
                          make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])));
                        if (it != domain.face_regions.end())
                          found = it->second[face_side(mesh, t, f)];
                      }
                    continue;
                  }
                const TetId u = tet_of(mesh.neighbor(t, f));
                if (region[u] == -2 && !mesh.is_ghost(u))
                  {
                    region[u] = -1;
                    stack.push_back(u);
                  }
              }
          }
        for (const TetId t : component)
          region[t] = found;
      }
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        {
          const auto v = mesh.tet(t);
          out.tets.push_back({id[v[0]], id[v[1]], id[v[2]], id[v[3]]});
          out.regions.push_back(region[t]);
        }
    return out;
  }
} // namespace intact
