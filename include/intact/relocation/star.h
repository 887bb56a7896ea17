/**
 * @file
 * The star of a point to relocate, as the relocation module sees it (paper
 * §4.2): the triangles of the star's boundary, oriented so that a valid
 * position P makes every tet (a, b, c, P) strictly positive.
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <optional>
#include <vector>

namespace intact
{
  /// An oriented triangle (a, b, c); its positive side is where orient3d(a, b, c, x) > 0.
  using Triangle3 = std::array<Point3, 3>;

  /**
   * Where a relocated point may go: strictly on the positive side of every
   * face of the star boundary, of every extra constraint triangle (for
   * instance "stay on this side of that facet"), and, if given, inside an
   * axis-aligned box.
   */
  struct StarBoundary
  {
    std::vector<Triangle3> faces;
    /// Further half-spaces, as oriented triangles; they bound but make no tet.
    std::vector<Triangle3> constraints;
    /// Optional closed box [lower, upper] the point must stay in.
    std::optional<std::array<Point3, 2>> box;
  };

  /// Exact test: every tet (face, p) and every constraint strictly positive, and p in the box.
  bool
  is_valid_position(const StarBoundary &star, const Point3 &p);

  /// The smallest gamma_quality() of the tets (face, p); negative if any is inverted.
  double
  min_quality(const StarBoundary &star, const Point3 &p);

  /// The smallest gamma_quality() of the tets (face, p), or, once a tet
  /// below @p floor is met, that tet's quality: enough to reject p.
  double
  min_quality_down_to(const StarBoundary &star, const Point3 &p, double floor);

  /// The smallest dihedral angle (degrees) of the tets (face, p); 0 if any is flat or inverted.
  double
  min_dihedral(const StarBoundary &star, const Point3 &p);

  /// The cosine of min_dihedral(): the largest of the tets' min_dihedral_cosine(); -1 without faces.
  double
  min_dihedral_cosine(const StarBoundary &star, const Point3 &p);

  /**
   * Is min_dihedral(star, p) > @p degrees, where @p degrees is
   * dihedral_degrees(@p cosine)?  A tet whose cosine is not below
   * @p cosine settles it (no) without the rest of the star or an
   * arccosine: the smoothing asks this of every candidate position, and
   * most lose.  The answer is the comparison's own.
   */
  bool
  min_dihedral_exceeds(const StarBoundary &star, const Point3 &p, double degrees, double cosine);

  /// The average of the distinct vertices of the star's faces.
  Point3
  star_vertex_centroid(const StarBoundary &star);
} // namespace intact
