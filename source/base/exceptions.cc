#include <intact/base/exceptions.h>

#include <cstdio>

namespace intact
{
  std::string
  to_string(const Point3 &p)
  {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "(%.17g, %.17g, %.17g)", p[0], p[1], p[2]);
    return buffer;
  }

  InvalidPointError::InvalidPointError(const std::size_t index, const Point3 &point)
    : Error("point " + std::to_string(index) + " has a non-finite coordinate " + to_string(point))
    , index(index)
    , point(point)
  {}

  RegionMarkerError::RegionMarkerError(const std::size_t index, const Point3 &point, const std::string &why)
    : Error("region point " + std::to_string(index) + " at " + to_string(point) + " " + why)
    , index(index)
    , point(point)
  {}

  HoleMarkerError::HoleMarkerError(const std::size_t index, const Point3 &point, const std::string &why)
    : Error("hole point " + std::to_string(index) + " at " + to_string(point) + " " + why)
    , index(index)
    , point(point)
  {}

  namespace
  {
    std::string
    describe(const std::vector<DuplicatePoint> &duplicates)
    {
      std::string s = std::to_string(duplicates.size()) + " duplicate point(s):";
      const std::size_t shown = std::min<std::size_t>(duplicates.size(), 10);
      for (std::size_t i = 0; i < shown; ++i)
        s += " point " + std::to_string(duplicates[i].index) + " equals point " +
             std::to_string(duplicates[i].original) + " at " + to_string(duplicates[i].point) +
             (i + 1 < shown ? ";" : "");
      if (shown < duplicates.size())
        s += " ... (" + std::to_string(duplicates.size() - shown) + " more)";
      return s;
    }
  } // namespace

  DuplicatePointError::DuplicatePointError(std::vector<DuplicatePoint> duplicates_)
    : Error(describe(duplicates_))
    , duplicates(std::move(duplicates_))
  {}

  DegenerateInputError::DegenerateInputError(const std::size_t n_points,
                                             const std::size_t n_distinct,
                                             const std::string &why)
    : Error("no 3D tetrahedralization of " + std::to_string(n_points) + " points (" +
            std::to_string(n_distinct) + " distinct): " + why)
    , n_points(n_points)
    , n_distinct(n_distinct)
  {}
} // namespace intact
