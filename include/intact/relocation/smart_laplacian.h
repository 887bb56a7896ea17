/**
 * @file
 * Smart Laplacian relocation (paper §4.3): the cheap first try.
 */
#pragma once

#include <intact/relocation/star.h>

#include <optional>

namespace intact
{
  /**
   * Moves @p p toward the centroid of the star's vertices: tries the
   * centroid itself and 1/2, 1/4, ... of the way (@p max_halvings
   * halvings), and keeps the try with the best worst gamma-quality among
   * those that make every tet strictly positive (exact predicates).  When
   * @p p is valid already, the worst quality must not drop.  "Smart" is
   * that acceptance test.
   *
   * Inside a non-convex star the centroid may lie outside the kernel
   * (the paper's Fig. 12); then no position is accepted and the caller
   * falls back to linear programming (relocate_point()).
   *
   * @return the new position, or nothing when no try is acceptable.
   */
  std::optional<Point3>
  smart_laplacian(const StarBoundary &star, const Point3 &p, unsigned int max_halvings = 3);
} // namespace intact
