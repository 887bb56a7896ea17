/**
 * @file
 * Triangulating a planar polygon facet without new vertices.
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace intact
{
  /// How far (relative to its diameter) a facet's corner may lie off its
  /// plane; the corpus's rounded quads are off by up to 4e-6.
  inline constexpr double planarity_tolerance = 1e-4;

  /**
   * Triangulates the simple planar polygon @p polygon (vertex ids into
   * @p points, in boundary order) by ear clipping, without new vertices.
   * Coplanarity is tested exactly (orient3d); the ears are found with exact
   * 2D orientations in the coordinate plane the polygon projects onto best,
   * which preserves every sign for exactly coplanar points.
   *
   * @return the triangles, in the polygon's orientation, or the reason it
   * cannot be done: fewer than three vertices, not planar, all collinear,
   * or not a simple polygon.
   */
  std::optional<std::vector<std::array<VertexId, 3>>>
  triangulate_polygon(const std::vector<Point3> &points, const std::vector<VertexId> &polygon, std::string &why_not);
} // namespace intact
