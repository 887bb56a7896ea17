#include <intact/geometry/apex_dihedral.h>

#include "geometry/vector_arithmetic.h"

namespace intact
{
  namespace
  {
    using Vec = internal::Vec3;
    using internal::half_minus_cross;
    using internal::norm;
    using internal::sub;
  } // namespace

  ApexDihedral::ApexDihedral(const Point3 &a, const Point3 &b, const Point3 &c)
    : a_(a)
    , b_(b)
    , ab_(sub(b, a))
    , ac_(sub(c, a))
    , bc_(sub(c, b))
    , base_(half_minus_cross(ab_, ac_))
    , base_length_(norm(base_))
  {}

  double
  ApexDihedral::cosine(const Point3 &p) const
  {
    // signed_volume(a, b, c, p), with its differences b - a and c - a kept.
    const Vec ap = sub(p, a_);
    const double volume = (ab_[0] * (ac_[1] * ap[2] - ac_[2] * ap[1]) - ab_[1] * (ac_[0] * ap[2] - ac_[2] * ap[0]) +
                           ab_[2] * (ac_[0] * ap[1] - ac_[1] * ap[0])) /
                          6.0;
    if (!(volume > 0))
      return 1.0;
    // The faces opposite a, b, c and p, as outward_area_vector() lists them.
    const std::array<Vec, 4> n{half_minus_cross(sub(p, b_), bc_), half_minus_cross(ac_, ap), half_minus_cross(ap, ab_),
                               base_};
    const std::array<double, 4> length{norm(n[0]), norm(n[1]), norm(n[2]), base_length_};
    return internal::largest_dihedral_cosine(n, length);
  }
} // namespace intact
