/**
 * @file
 * An input triangle as the pieces its split edges make of it (paper §3):
 * once Steiner points split some of its edges, the triangle is a polygon,
 * and its subfaces are a triangulation of that polygon.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <array>
#include <cstdint>
#include <vector>

namespace intact
{
  /**
   * A triangulation of input triangle @p facet with the points of its three
   * edge chains as vertices and no other: the triangle itself if no edge is
   * split, else exact ear clipping in the triangle's projection, which at
   * each step takes the valid ear with the largest smallest angle.  Each
   * piece keeps the triangle's orientation.  Empty if the polygon cannot be
   * clipped (a chain point lies off its edge so far that the polygon is
   * not simple in the projection).
   */
  std::vector<std::array<VertexId, 3>>
  facet_pieces(const BoundaryConstraints &bc, const SurfaceMesh &surface, std::uint32_t facet,
               const std::vector<Point3> &points);
} // namespace intact
