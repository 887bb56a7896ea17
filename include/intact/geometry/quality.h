/**
 * @file
 * Element quality measures, as the paper defines them (Tables 1 and 2),
 * for one tetrahedron.  Floating point throughout: these measure, they
 * never decide anything combinatorial (orient3d() does that).
 */
#pragma once

#include <intact/base/types.h>

#include <array>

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

  /// Edge aspect ratio (Table 2): shortest edge / longest edge, in [0, 1].
  double
  edge_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /**
   * Radius aspect ratio, normalised: 3 inradius / circumradius, 1 for the
   * regular tetrahedron and 0 for a flat one.  (Table 2 of the paper lists
   * inradius / circumradius, which is this divided by 3.)
   */
  double
  radius_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /// The six dihedral angles in degrees, at edges (a,b) (a,c) (a,d) (b,c) (b,d) (c,d).
  std::array<double, 6>
  dihedral_angles(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /// The smallest of dihedral_angles(), in degrees.
  double
  min_dihedral_angle(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /**
   * The cosine of the smallest dihedral angle, 1 for a flat or inverted
   * tet: min_dihedral_angle() is dihedral_degrees() of it.  The arccosine
   * falls, so the worst angle of several tets is the angle of their
   * largest cosine, one arccosine instead of one per tet (the optimisation
   * judges every move by the worst angle of a star or a ring).
   */
  double
  min_dihedral_cosine(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /// The angle in degrees of a cosine from min_dihedral_cosine().
  double
  dihedral_degrees(double cosine);

  /**
   * Is min_dihedral_angle() below the angle whose cosine is @p cos_bound
   * (an angle of at most 90 degrees)?  The same test without square
   * roots or arccosine: the optimisation asks it of every tet it looks
   * at, and the angle itself only of the few it works on.  Up to rounding
   * at the bound itself, the answer is min_dihedral_angle() < bound.
   */
  bool
  has_dihedral_below(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, double cos_bound);

  /**
   * has_dihedral_below() for two bounds at once, on one set of face
   * normals: each answer is the one the single test gives (PoorTetCache
   * asks both of nearly every tet).
   */
  std::array<bool, 2>
  has_dihedral_below(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d,
                     const std::array<double, 2> &cos_bounds);

  /**
   * The centre of the sphere through the four points, in floating point.
   * For a flat tet the division by its volume makes it far away or
   * non-finite; callers check with std::isfinite.
   */
  Point3
  circumcenter(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);

  /// Circumradius / shortest edge: the Delaunay-refinement measure (Shewchuk's radius-edge ratio).
  double
  radius_edge_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d);
} // namespace intact
