/**
 * @file
 * The plane of a facet read from a file: whether its corners are planar
 * within planarity_tolerance, and which coordinate to drop so that exact 2D
 * orientations decide its triangulation.  Private to the readers.
 */
#pragma once

#include <intact/base/types.h>

#include <string>
#include <vector>

namespace intact::internal
{
  /**
   * The coordinate (0, 1 or 2) to drop for the facet whose closed loops are
   * @p loops (Newell's normal summed over them) and whose corners are
   * @p corners, or -1 with the reason in @p why_not: no area, or a corner
   * farther than planarity_tolerance (relative to the diameter) from the
   * plane through the corners' centroid.
   */
  int
  facet_projection(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &loops,
                   const std::vector<VertexId> &corners, std::string &why_not);
} // namespace intact::internal
