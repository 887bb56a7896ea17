/**
 * @file
 * Insertion order for incremental Delaunay: a biased randomized insertion
 * order (BRIO) with a Hilbert curve inside each round.
 */
#pragma once

#include <intact/base/types.h>

#include <cstdint>
#include <vector>

namespace intact
{
  /**
   * The indices of @p points in the order in which to insert them.
   *
   * Successive points of a Hilbert order are close, so the walk from the
   * last created tet is short; the randomised rounds (Amenta, Choi and
   * Rote's BRIO) keep the expected cavity sizes of a random insertion
   * order.  The order is CGAL's spatial_sort with its default, fixed seed:
   * the same input gives the same order on every run.
   */
  std::vector<std::uint32_t>
  spatial_sort_order(const std::vector<Point3> &points);
} // namespace intact
