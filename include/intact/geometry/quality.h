/**
 * @file
 * Element quality measures (the paper's Table 2 definitions).
 */
#pragma once

#include <intact/base/types.h>

namespace intact
{
  /// Signed volume of (a, b, c, d): det(b - a, c - a, d - a) / 6, in
  /// floating point.  For measuring only; signs are decided by orient3d().
  double
  signed_volume(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /**
   * The paper's gamma-quality, 72 sqrt(3) V / (sum of squared edge
   * lengths)^(3/2): 1 for the regular tetrahedron, 0 for a flat one,
   * negative for an inverted one.
   */
  double
  gamma_quality(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);
} // namespace intact
