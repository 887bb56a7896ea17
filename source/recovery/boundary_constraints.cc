#include <intact/mesh/triangle_sides.h>
#include <intact/recovery/boundary_constraints.h>

#include "base/assert.h"

#include <algorithm>

namespace intact
{
  BoundaryConstraints
  BoundaryConstraints::from_surface(const SurfaceMesh &surface)
  {
    BoundaryConstraints bc;
    // Each run of sides is an edge, its triangles in ascending order.
    const std::vector<TriangleSide> sides = sorted_triangle_sides(surface);
    bc.facet_edges.resize(surface.triangles.size());
    bc.facet_steiner.resize(surface.triangles.size());
    bc.edge_facet_list.reserve(sides.size());
    for (std::size_t k = 0; k < sides.size(); ++k)
      {
        if (k == 0 || sides[k].low != sides[k - 1].low || sides[k].high != sides[k - 1].high)
          {
            bc.edges.push_back({sides[k].low, sides[k].high});
            bc.edge_facet_start.push_back(static_cast<std::uint32_t>(bc.edge_facet_list.size()));
          }
        const std::uint32_t e = static_cast<std::uint32_t>(bc.edges.size() - 1);
        bc.facet_edges[sides[k].triangle][sides[k].side] = e;
        bc.edge_facet_list.push_back(sides[k].triangle);
      }
    bc.edge_facet_start.push_back(static_cast<std::uint32_t>(bc.edge_facet_list.size()));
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
  BoundaryConstraints::chain(const std::uint32_t e) const
  {
    if (const auto it = split_chains.find(e); it != split_chains.end())
      return it->second;
    return {edges[e][0], edges[e][1]};
  }

  void
  BoundaryConstraints::set_chain(const std::uint32_t e, std::vector<VertexId> points)
  {
    Assert(points.size() >= 2, dealii::ExcMessage("a chain has its edge's two vertices at least"));
    split_chains[e] = std::move(points);
  }

  void
  BoundaryConstraints::remove_from_chain(const std::uint32_t e, const VertexId v)
  {
    if (const auto it = split_chains.find(e); it != split_chains.end())
      std::erase(it->second, v);
  }

  std::vector<VertexId>
  BoundaryConstraints::facet_points(const SurfaceMesh &surface, const std::uint32_t facet) const
  {
    std::vector<VertexId> points(surface.triangles[facet].begin(), surface.triangles[facet].end());
    for (const std::uint32_t e : facet_edges[facet])
      if (const auto it = split_chains.find(e); it != split_chains.end())
        points.insert(points.end(), it->second.begin() + 1, it->second.end() - 1);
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
