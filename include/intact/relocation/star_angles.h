/**
 * @file
 * The worst dihedral angle of a star at many positions of its centre, as
 * the optimisation's searches ask it (paper §4.2's star, with the worst
 * angle as the objective).
 */
#pragma once

#include <intact/geometry/apex_dihedral.h>
#include <intact/relocation/star.h>

#include <vector>

namespace intact
{
  /**
   * min_dihedral_cosine() and min_dihedral_exceeds() of one star, with the
   * parts of each face's tets that do not move computed once
   * (ApexDihedral), and the faces that reject candidate positions tried
   * first: a search looks at many nearby positions, and the same one or
   * two tets reject most of them.  The answers are those of the functions
   * in relocation/star.h, bit for bit, whatever the order.
   */
  class StarAngles
  {
  public:
    explicit StarAngles(const StarBoundary &star);

    /// min_dihedral_cosine(star, p).
    double
    cosine(const Point3 &p) const;

    /// min_dihedral_exceeds(star, p, degrees, cosine); a face that settles "no" moves to the front.
    bool
    exceeds(const Point3 &p, double degrees, double cosine);

  private:
    std::vector<ApexDihedral> faces_;
    /// The order in which exceeds() tries faces_.
    std::vector<unsigned int> order_;
  };
} // namespace intact
