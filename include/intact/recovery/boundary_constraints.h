/**
 * @file
 * The ledger of the boundary while it is being recovered: which input edge
 * is split into which chain of subsegments, which mesh face is a piece
 * (subface) of which input triangle, and every Steiner point with its host
 * and state.  Algorithm 1 of the paper only ever asks three questions of
 * the boundary — "which points lie on this facet?", "which facet does this
 * constrained face belong to?", "which chain holds this edge point?" — and
 * this is where they are answered, so that the tet mesh itself carries no
 * more than its constraint bits.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <unordered_map>
#include <vector>

namespace intact
{
  /// A triangle named by its sorted vertex ids.
  using FaceKey = std::array<VertexId, 3>;

  struct FaceKeyHash
  {
    std::size_t
    operator()(const FaceKey &k) const noexcept
    {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (const VertexId v : k)
        h = (h ^ v) * 0xFF51AFD7ED558CCDull;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };

  inline FaceKey
  make_face_key(VertexId a, VertexId b, VertexId c)
  {
    if (a > b)
      std::swap(a, b);
    if (b > c)
      std::swap(b, c);
    if (a > b)
      std::swap(a, b);
    return {a, b, c};
  }

  /// An edge named by its two vertex ids, either order.
  inline std::uint64_t
  make_edge_key(const VertexId a, const VertexId b)
  {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  }

  /// Where a Steiner point was put (paper §3): on an input edge, on an input
  /// facet, or the extra barycentre point of §3.2.2 Cases I and II.
  enum class SteinerKind : std::uint8_t
  {
    edge,
    face,
    extra,
  };

  /// on_boundary: a vertex of boundary subfaces.  suppressed: taken out of
  /// the boundary topologically (§3.1.1, §3.2.1) but still where it was, so
  /// some of its tets are flat.  interior: relocated, every tet positive.
  enum class SteinerState : std::uint8_t
  {
    on_boundary,
    suppressed,
    interior,
  };

  struct SteinerPoint
  {
    VertexId vertex;
    SteinerKind kind;
    /// The input edge (index into BoundaryConstraints::edges) or triangle.
    std::uint32_t host;
    SteinerState state;
    /// Times relocate_suppressed() has tried to unlock it (neighbours,
    /// swaps, cavities), and to remesh its neighbourhood: both capped, as
    /// more tries mostly repeat the same refusals (part.off tried each of
    /// its last 20 points up to 300 times, before the caps).
    unsigned int unlock_tries = 0, remesh_tries = 0;
  };

  struct BoundaryConstraints
  {
    /// The distinct input edges, each as (smaller id, larger id), sorted.
    std::vector<std::array<VertexId, 2>> edges;
    /// The input triangles on each edge (two on a manifold surface), in
    /// ascending order, as compressed rows: facets_of_edge() reads them.
    /// Flat arrays, and chains below only for split edges: a vector per
    /// edge made from_surface() and the copy for a retry cost 75 ms each
    /// on hammer.obj's 90,240 edges (doc/recovery.md, session 13).
    std::vector<std::uint32_t> edge_facet_start, edge_facet_list;
    /// The chains of the edges with Steiner points, end to end, by edge
    /// index; an edge not here is its own chain.
    std::map<std::uint32_t, std::vector<VertexId>> split_chains;
    /// Per input triangle, the indices of its three edges (edge k joins
    /// corners k and k+1).
    std::vector<std::array<std::uint32_t, 3>> facet_edges;
    /// Per input triangle, the face Steiner points still on it.
    std::vector<std::vector<VertexId>> facet_steiner;
    /// Every recovered boundary face (input triangle or subface) -> its triangle.
    std::unordered_map<FaceKey, std::uint32_t, FaceKeyHash> subfaces;
    std::vector<SteinerPoint> steiner;
    /// Mesh vertex -> index into steiner.
    std::unordered_map<VertexId, std::uint32_t> steiner_of_vertex;
    /**
     * Neighbourhoods of locked points that relocate_suppressed() may still
     * mesh again (remesh_locked_point(), a recovery each) in this
     * suppression attempt.  A run that needs more fails anyway, slowly:
     * part.off's first route spent 82 s in 188 of them and failed.
     */
    unsigned int remesh_budget = 48;

    static BoundaryConstraints
    from_surface(const SurfaceMesh &surface);

    /// The index of input edge (a, b); edges.size() if it is none.
    std::uint32_t
    edge_index(VertexId a, VertexId b) const;

    /// The input triangles on edge @p e, ascending.
    std::span<const std::uint32_t>
    facets_of_edge(std::uint32_t e) const
    {
      return {edge_facet_list.data() + edge_facet_start[e], edge_facet_list.data() + edge_facet_start[e + 1]};
    }

    /// The current chain of edge @p e, end to end.
    std::vector<VertexId>
    chain(std::uint32_t e) const;

    /// Makes @p points (from one end of @p e to the other) its chain.
    void
    set_chain(std::uint32_t e, std::vector<VertexId> points);

    /// Takes Steiner point @p v out of the chain of @p e.
    void
    remove_from_chain(std::uint32_t e, VertexId v);

    /// The corners, the points of the three edge chains and the face
    /// Steiner points of triangle @p facet: every vertex its subfaces may use.
    std::vector<VertexId>
    facet_points(const SurfaceMesh &surface, std::uint32_t facet) const;

    /// Adds a Steiner point in state on_boundary and returns its index.
    std::uint32_t
    add_steiner(VertexId v, SteinerKind kind, std::uint32_t host);

    /// Boundary Steiner points not yet suppressed, and suppressed ones not yet relocated.
    std::size_t
    count(SteinerState state) const;
  };
} // namespace intact
