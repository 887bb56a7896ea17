#include <intact/geometry/quality.h>
#include <intact/relocation/star_angles.h>

#include <algorithm>
#include <numeric>

namespace intact
{
  StarAngles::StarAngles(const StarBoundary &star)
    : order_(star.faces.size())
  {
    faces_.reserve(star.faces.size());
    for (const Triangle3 &f : star.faces)
      faces_.emplace_back(f[0], f[1], f[2]);
    std::iota(order_.begin(), order_.end(), 0u);
  }

  double
  StarAngles::cosine(const Point3 &p) const
  {
    double largest = -1;
    for (const ApexDihedral &f : faces_)
      largest = std::max(largest, f.cosine(p));
    return largest;
  }

  bool
  StarAngles::exceeds(const Point3 &p, const double degrees, const double cosine)
  {
    if (faces_.empty())
      return 180 > degrees;
    double largest = -1;
    for (auto i = order_.begin(); i != order_.end(); ++i)
      {
        const double c = faces_[*i].cosine(p);
        if (c >= cosine)
          {
            std::rotate(order_.begin(), i, i + 1);
            return false;
          }
        largest = std::max(largest, c);
      }
    return dihedral_degrees(largest) > degrees;
  }
} // namespace intact
