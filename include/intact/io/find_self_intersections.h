/**
 * @file
 * Pairs of input triangles that intersect other than in a shared vertex or
 * a shared edge: a surface that crosses itself bounds no volume, and the
 * user needs the triangles named, not a failed recovery.  Bounding boxes
 * are paired by CGAL's box intersection; each pair is then decided by
 * exact predicates.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <cstdint>
#include <vector>

namespace intact
{
  struct TrianglePair
  {
    std::uint32_t first, second;
  };

  /**
   * The intersecting pairs of non-degenerate triangles of @p surface (at
   * most @p max_pairs, smallest first), with their total count in
   * @p n_pairs.  Triangles that share an edge intersect when they fold
   * onto each other (coplanar, on the same side); triangles that share a
   * vertex when an edge of one crosses the other, or, coplanar, when their
   * corners overlap.
   */
  std::vector<TrianglePair>
  find_self_intersections(const SurfaceMesh &surface, std::size_t max_pairs, std::size_t &n_pairs);
  /**
   * A point where the two triangles of @p pair meet, for messages: where
   * an edge of one passes through the other, or, for triangles in one
   * plane, a corner of one inside the other; the centroid of the first if
   * neither (folded neighbours).  The tests are exact, the point is
   * interpolated in floating point.  The verdict that they cross is
   * find_self_intersections()'s.
   */
  Point3
  contact_point(const SurfaceMesh &surface, const TrianglePair &pair);
} // namespace intact
