/**
 * @file
 * The axis-aligned bounding box of a point set: the reach of a ray, the
 * size a tolerance or a range is relative to.
 */
#pragma once

#include <intact/base/types.h>

#include <algorithm>
#include <array>
#include <vector>

namespace intact
{
  /// The lowest and the highest corner of @p points' box.
  /// @pre @p points is not empty.
  inline std::array<Point3, 2>
  bounding_box(const std::vector<Point3> &points)
  {
    Point3 lo = points.front(), hi = lo;
    for (const Point3 &p : points)
      for (unsigned int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    return {lo, hi};
  }
} // namespace intact
