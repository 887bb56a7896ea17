/**
 * @file
 * Structured exceptions for invalid user input.
 *
 * Every exception carries the ids (and where useful the coordinates) of the
 * offending elements, so that a caller can report exactly what is wrong and
 * a test can assert it.  They derive from std::runtime_error rather than
 * deal.II's ExceptionBase because deal.II's exceptions.h pulls MPI and
 * Sacado into every translation unit (about 4.6 s each); inside source
 * files deal.II's Assert still guards internal invariants.
 *
 * Expected local failures (a flip that is impossible, an infeasible LP) are
 * never exceptions: they are return values.
 */
#pragma once

#include <intact/base/types.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace intact
{
  /// Base of all intact exceptions about user input.
  class Error : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// A point with a NaN or infinite coordinate.
  class InvalidPointError : public Error
  {
  public:
    InvalidPointError(std::size_t index, const Point3 &point);
    /// Index of the point in the caller's array.
    std::size_t index;
    /// Its coordinates as given.
    Point3 point;
  };

  /// One exactly duplicated input point.
  struct DuplicatePoint
  {
    /// Index of the repeated point in the caller's array.
    std::size_t index;
    /// Index of the first point with identical coordinates.
    std::size_t original;
    /// The shared coordinates.
    Point3 point;
  };

  /// Input points that repeat exactly, when the caller asked to reject them.
  class DuplicatePointError : public Error
  {
  public:
    explicit DuplicatePointError(std::vector<DuplicatePoint> duplicates);
    /// Every duplicate found, in input order.
    std::vector<DuplicatePoint> duplicates;
  };

  /// A point set with no three-dimensional hull (fewer than four distinct
  /// points, or all of them collinear or coplanar).
  class DegenerateInputError : public Error
  {
  public:
    DegenerateInputError(std::size_t n_points, std::size_t n_distinct, const std::string &why);
    std::size_t n_points;
    std::size_t n_distinct;
  };

  /// A region point that names no region or contradicts another one
  /// (recovery/name_regions.h).
  class RegionMarkerError : public Error
  {
  public:
    RegionMarkerError(std::size_t index, const Point3 &point, const std::string &why);
    /// Index of the region point in RecoveryOptions::regions.
    std::size_t index;
    Point3 point;
  };

  /// A hole point that names no cell of the domain (on the surface, or
  /// outside it), or hole points that leave nothing to mesh
  /// (recovery/remove_exterior.h).
  class HoleMarkerError : public Error
  {
  public:
    HoleMarkerError(std::size_t index, const Point3 &point, const std::string &why);
    /// Index of the hole point in RecoveryOptions::holes.
    std::size_t index;
    Point3 point;
  };

  /// Writes a point as "(x, y, z)" with full precision, for messages.
  std::string to_string(const Point3 &p);
} // namespace intact
