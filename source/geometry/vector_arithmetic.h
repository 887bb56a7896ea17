/**
 * @file
 * The few vector operations of the floating-point quality measures, in one
 * place: geometry/quality.cc and geometry/apex_dihedral.cc must form the
 * same doubles the same way (ApexDihedral::cosine() is
 * min_dihedral_cosine(), bit for bit).  Private to the library.
 */
#pragma once

#include <intact/base/types.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace intact::internal
{
  using Vec3 = std::array<double, 3>;

  inline Vec3
  sub(const Point3 &p, const Point3 &q)
  {
    return {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  }

  inline Vec3
  cross(const Vec3 &u, const Vec3 &v)
  {
    return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  }

  inline double
  dot(const Vec3 &u, const Vec3 &v)
  {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  }

  inline double
  norm(const Vec3 &u)
  {
    return std::sqrt(dot(u, u));
  }

  /// -cross(u, v) / 2: the outward area vector of a face from its two edges.
  inline Vec3
  half_minus_cross(const Vec3 &u, const Vec3 &v)
  {
    const Vec3 n = cross(u, v);
    return {-0.5 * n[0], -0.5 * n[1], -0.5 * n[2]};
  }

  /**
   * The largest cosine of a dihedral angle of a tet, from its four outward
   * area vectors @p n and their lengths: the cosine of the angle between
   * faces i and j is -n_i . n_j / (|n_i| |n_j|), and a face of no area
   * counts as an angle of 0.
   */
  inline double
  largest_dihedral_cosine(const std::array<Vec3, 4> &n, const std::array<double, 4> &length)
  {
    double largest = -1.0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        {
          const double den = length[i] * length[j];
          largest = std::max(largest, den > 0 ? -dot(n[i], n[j]) / den : 1.0);
        }
    return largest;
  }
} // namespace intact::internal
