/**
 * @file
 * The sides of a surface's triangles, sorted so that the sides of one edge
 * are adjacent: the input checks (open edges, fans, orientation) and the
 * recovery's ledger of input edges all start from this one sort.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <cstdint>
#include <tuple>
#include <vector>

namespace intact
{
  /// Side @p side of triangle @p triangle (it joins corners side and side + 1).
  struct TriangleSide
  {
    /// The two ends, smaller id first.
    VertexId low, high;
    std::uint32_t triangle;
    std::uint8_t side;
    /// The triangle runs low -> high along this side.
    bool forward;

    bool
    operator<(const TriangleSide &o) const
    {
      return std::tie(low, high, triangle, side) < std::tie(o.low, o.high, o.triangle, o.side);
    }
  };

  /// Every side of every triangle of @p s, sorted by (low, high, triangle, side).
  std::vector<TriangleSide>
  sorted_triangle_sides(const SurfaceMesh &s);
} // namespace intact
