// The moved neighbourhood follows the interface: a discrete harmonic
// extension of the displacement over a band of free vertices, so that a
// rigid motion larger than an element does not simply invert the first
// layer of tets.  Dirichlet data: the moved vertices' displacement, zero
// at every vertex outside the band (the rest of the mesh stays put).
#include "remesh_state.h"

#include <algorithm>
#include <unordered_map>

namespace intact::remesh
{
  std::vector<std::pair<VertexId, Point3>>
  relax_vertices(const RemeshState &state, const std::vector<VertexId> &moved, const std::vector<Point3> &displacement,
                 const RemeshOptions &options)
  {
    std::unordered_map<VertexId, Point3> fixed; // moved vertices and their displacement
    for (std::size_t i = 0; i < moved.size(); ++i)
      fixed[moved[i]] = displacement[i];
    // The band: free vertices within relax_layers edges, by breadth-first layers.
    std::unordered_map<VertexId, std::size_t> slot;
    std::vector<VertexId> band, frontier = moved;
    std::vector<std::vector<VertexId>> neighbours;
    auto neighbours_of = [&](const VertexId v) {
      std::vector<VertexId> n;
      for (const TetId t : state.vertex_tets[v])
        for (const VertexId w : state.tets[t])
          if (w != v)
            n.push_back(w);
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      return n;
    };
    for (unsigned int layer = 0; layer < options.relax_layers && !frontier.empty(); ++layer)
      {
        std::vector<VertexId> next;
        for (const VertexId v : frontier)
          for (const VertexId w : neighbours_of(v))
            if (w >= state.n_surface && !slot.count(w))
              {
                slot[w] = band.size();
                band.push_back(w);
                next.push_back(w);
              }
        frontier = std::move(next);
      }
    for (const VertexId v : band)
      neighbours.push_back(neighbours_of(v));
    // Jacobi sweeps of u = mean of the neighbours' u.
    std::vector<Point3> u(band.size(), Point3{0, 0, 0}), next(band.size());
    for (unsigned int sweep = 0; sweep < options.relax_sweeps; ++sweep)
      {
        for (std::size_t i = 0; i < band.size(); ++i)
          {
            Point3 sum{0, 0, 0};
            for (const VertexId w : neighbours[i])
              {
                const Point3 *d = nullptr;
                if (const auto f = fixed.find(w); f != fixed.end())
                  d = &f->second;
                else if (const auto s = slot.find(w); s != slot.end())
                  d = &u[s->second];
                if (d)
                  for (int k = 0; k < 3; ++k)
                    sum[k] += (*d)[k];
              }
            const double n = static_cast<double>(std::max<std::size_t>(1, neighbours[i].size()));
            next[i] = {sum[0] / n, sum[1] / n, sum[2] / n};
          }
        u.swap(next);
      }
    std::vector<std::pair<VertexId, Point3>> result;
    for (std::size_t i = 0; i < band.size(); ++i)
      result.emplace_back(band[i], u[i]);
    return result;
  }
} // namespace intact::remesh
