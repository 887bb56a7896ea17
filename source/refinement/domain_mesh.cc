#include <intact/base/exceptions.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/constraints.h>
#include <intact/refinement/domain_mesh.h>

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

    /// Mean incident input edge length at input vertices, mean incident mesh edge elsewhere.
    std::vector<double>
    vertex_sizes(const SurfaceMesh &surface, const VolumeMesh &volume)
    {
      std::vector<double> sum(volume.points.size(), 0.0);
      std::vector<unsigned int> count(volume.points.size(), 0);
      std::unordered_set<std::uint64_t> seen;
      const auto add = [&](const VertexId a, const VertexId b) {
        if (!seen.insert(make_edge_key(a, b)).second)
          return;
        const double l = distance(volume.points[a], volume.points[b]);
        for (const VertexId v : {a, b})
          {
            sum[v] += l;
            ++count[v];
          }
      };
      for (const auto &t : surface.triangles)
        for (int i = 0; i < 3; ++i)
          add(t[i], t[(i + 1) % 3]);
      const std::size_t n_fixed = surface.points.size();
      for (const auto &t : volume.tets)
        for (const auto &e : tet_numbering::edge_vertex)
          if (t[e[0]] >= n_fixed || t[e[1]] >= n_fixed)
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
    domain.vertex_size = vertex_sizes(surface, volume);
    std::unordered_set<std::uint64_t> input_edges;
    for (const auto &t : surface.triangles)
      {
        domain.face_regions.emplace(make_face_key(t[0], t[1], t[2]), std::array<int, 2>{-1, -1});
        for (int i = 0; i < 3; ++i)
          input_edges.insert(make_edge_key(t[i], t[(i + 1) % 3]));
      }
    TetMesh &mesh = domain.mesh;
    // build_from_tets() keeps the tets in list order, so slot t is volume.tets[t].
    for (TetId t = 0; t < volume.tets.size(); ++t)
      {
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &fv = tet_numbering::face_vertex[f];
            const FaceKey key = make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]));
            const auto it = domain.face_regions.find(key);
            if (it == domain.face_regions.end())
              {
                if (mesh.is_ghost(tet_of(mesh.neighbor(t, f))))
                  throw Error("tet " + std::to_string(t) + " has a boundary face (" + std::to_string(key[0]) +
                                  ", " + std::to_string(key[1]) + ", " + std::to_string(key[2]) +
                                  ") that is no input triangle");
                continue;
              }
            it->second[face_side(mesh, t, f)] = volume.regions[t];
            set_face_constrained(mesh, make_face(t, f));
          }
        std::uint16_t flags = mesh.flags(t);
        for (unsigned int e = 0; e < 6; ++e)
          if (input_edges.count(make_edge_key(mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                              mesh.vertex(t, tet_numbering::edge_vertex[e][1]))))
            flags |= TetMesh::constrained_edge_0 << e;
        mesh.set_flags(t, flags);
      }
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
