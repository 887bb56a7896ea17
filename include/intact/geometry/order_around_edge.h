/**
 * @file
 * The cyclic order of half-planes around a line, decided by exact
 * predicates.  Where several solids touch along an edge (a CAD assembly),
 * the boundary faces at the edge alternate between solid sectors and
 * exterior wedges only in this order, and the ghost tets closing the
 * exterior must follow it.
 */
#pragma once

#include <intact/base/types.h>

#include <cstddef>
#include <vector>

namespace intact
{
  /**
   * Sorts the half-planes bounded by the line a-b through the points
   * @p apexes (none on that line) by their angle turning about the axis
   * a -> b, starting from the half-plane of apexes[0], in the sense in which
   * orient3d(a, b, p, q) > 0 says that q follows p by less than half a turn.
   * Returns the indices into @p apexes in that order.  Half-planes that
   * coincide keep their input order.  Every decision is an exact orient3d or
   * coplanar orientation; nothing is measured.
   */
  std::vector<std::size_t>
  order_around_edge(const Point3 &a, const Point3 &b, const std::vector<Point3> &apexes);
} // namespace intact
