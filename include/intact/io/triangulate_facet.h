/**
 * @file
 * Triangulating a planar facet given as TetGen gives it: several polygons
 * (outer boundaries, boundaries of holes), segments and isolated points
 * inside it, and hole points, without new vertices.
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace intact
{
  /**
   * Triangulates a planar facet: @p polygons are vertex-id lists into
   * @p points, each a closed loop (3 or more corners), a segment (2) or a
   * single point (1) that must become a vertex of the triangulation.
   *
   * The facet is what TetGen makes of it: the constrained Delaunay
   * triangulation of all loop edges and segments, less what is reachable
   * from outside every loop without crossing an edge, less what is
   * reachable from each of @p holes (projected onto the facet's plane)
   * the same way.  So a loop inside another loop is a hole only when a
   * hole point says so; otherwise its edges are kept as edges.
   *
   * Planarity is judged as for triangulate_polygon() (planarity_tolerance);
   * every combinatorial decision uses exact 2D orientations in the
   * coordinate plane the facet projects onto best.  Nothing is added:
   * edges that cross or touch, a vertex on another edge, two vertices at
   * the same place, a hole point on an edge or outside the facet, or a
   * vertex no triangle keeps (a segment outside the facet or inside a
   * hole) are refused, with the reason in @p why_not.
   *
   * @return triangles oriented as the first loop is, in a deterministic order.
   */
  std::optional<std::vector<std::array<VertexId, 3>>>
  triangulate_facet(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &polygons,
                    const std::vector<Point3> &holes, std::string &why_not);
} // namespace intact
