/**
 * @file
 * min_dihedral_cosine() of the tets (a, b, c, p) over one fixed triangle
 * (a, b, c) and an apex p that moves: what the climb's searches
 * (optimization/climb_vertex.h) ask of every face of a vertex star at
 * every candidate position (paper §4.2's stars).
 */
#pragma once

#include <intact/base/types.h>

#include <array>

namespace intact
{
  /**
   * The parts of min_dihedral_cosine(a, b, c, p) that do not depend on p,
   * computed once: the edge vectors and the area vector of (a, b, c) with
   * its length, one square root of four.  cosine() repeats the remaining
   * operations of min_dihedral_cosine() in the same order, so the two give
   * the same double: a search that switches to it finds the same points.
   */
  class ApexDihedral
  {
  public:
    ApexDihedral(const Point3 &a, const Point3 &b, const Point3 &c);

    /// min_dihedral_cosine(a, b, c, p), bit for bit.
    double
    cosine(const Point3 &p) const;

  private:
    using Vec = std::array<double, 3>;
    Point3 a_, b_;
    /// b - a, c - a and c - b.
    Vec ab_, ac_, bc_;
    /// The outward area vector of (a, b, c), opposite p, and its length.
    Vec base_;
    double base_length_;
  };
} // namespace intact
