#include <intact/recovery/boundary_constraints.h>

#include <algorithm>

namespace intact
{
  BoundaryConstraints
  BoundaryConstraints::from_surface(const SurfaceMesh &surface)
  {
    BoundaryConstraints bc;
    for (const auto &t : surface.triangles)
      for (unsigned int i = 0; i < 3; ++i)
        bc.edges.push_back({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    std::sort(bc.edges.begin(), bc.edges.end());
    bc.edges.erase(std::unique(bc.edges.begin(), bc.edges.end()), bc.edges.end());
    bc.edge_facets.resize(bc.edges.size());
    bc.chains.resize(bc.edges.size());
    for (std::size_t e = 0; e < bc.edges.size(); ++e)
      bc.chains[e] = {bc.edges[e][0], bc.edges[e][1]};
    bc.facet_edges.resize(surface.triangles.size());
    bc.facet_steiner.resize(surface.triangles.size());
    for (std::uint32_t f = 0; f < surface.triangles.size(); ++f)
      for (unsigned int i = 0; i < 3; ++i)
        {
          const auto &t = surface.triangles[f];
          const std::uint32_t e = bc.edge_index(t[i], t[(i + 1) % 3]);
          bc.facet_edges[f][i] = e;
          bc.edge_facets[e].push_back(f);
        }
    return bc;
  }

  std::uint32_t
  BoundaryConstraints::edge_index(const VertexId a, const VertexId b) const
  {
    const std::array<VertexId, 2> key{std::min(a, b), std::max(a, b)};
    const auto it = std::lower_bound(edges.begin(), edges.end(), key);
    return it != edges.end() && *it == key ? static_cast<std::uint32_t>(it - edges.begin())
                                           : static_cast<std::uint32_t>(edges.size());
  }

  std::vector<VertexId>
  BoundaryConstraints::facet_points(const SurfaceMesh &surface, const std::uint32_t facet) const
  {
    std::vector<VertexId> points(surface.triangles[facet].begin(), surface.triangles[facet].end());
    for (const std::uint32_t e : facet_edges[facet])
      points.insert(points.end(), chains[e].begin() + 1, chains[e].end() - 1);
    points.insert(points.end(), facet_steiner[facet].begin(), facet_steiner[facet].end());
    std::sort(points.begin(), points.end());
    return points;
  }

  std::uint32_t
  BoundaryConstraints::add_steiner(const VertexId v, const SteinerKind kind, const std::uint32_t host)
  {
    const auto index = static_cast<std::uint32_t>(steiner.size());
    steiner.push_back({v, kind, host, SteinerState::on_boundary, 0, 0});
    steiner_of_vertex[v] = index;
    return index;
  }

  std::size_t
  BoundaryConstraints::count(const SteinerState state) const
  {
    return static_cast<std::size_t>(
      std::count_if(steiner.begin(), steiner.end(), [&](const SteinerPoint &s) { return s.state == state; }));
  }
} // namespace intact
