/**
 * @file
 * Relocating a point so that every tet of its star is strictly positive:
 * smart Laplacian first, linear programming if that fails (paper §4.3, "the
 * combination of the paper's implementation").
 */
#pragma once

#include <intact/relocation/feasible_region.h>
#include <intact/relocation/star.h>

#include <string>

namespace intact
{
  /// Which point of the feasible region the LP relocation moves to.
  enum class RegionPoint
  {
    /// The centre of the largest inscribed ball: one LP, no region vertices.
    chebyshev_centre,
    /// The barycentre (vertex average) of the region, as in the paper.
    barycentre,
    /// The best of several candidates in the region (Chebyshev centre,
    /// barycentre, points toward each region vertex) by the worst
    /// gamma-quality of the star's tets.
    best_quality,
  };

  /// Options of relocate_point().
  struct RelocationOptions
  {
    /// Try the smart Laplacian before the LP.
    bool laplacian_first = true;
    /// Which region point the LP relocation takes; see doc/relocation.md
    /// for the measurement behind the default.
    RegionPoint region_point = RegionPoint::best_quality;
  };

  /// The outcome of relocate_point(): a position or the reason there is none.
  struct Relocation
  {
    enum class Status
    {
      moved,
      /// No position makes every tet positive (paper §3: a locked point).
      locked,
      /// The star has a zero-area face: no position can work.
      degenerate,
    };
    enum class Method
    {
      none,
      laplacian,
      linear_programming,
    };
    Status status = Status::locked;
    Method method = Method::none;
    /// The new position (exactly valid: is_valid_position() holds) when moved.
    Point3 position{0, 0, 0};
    /// Worst gamma-quality of the star's tets at the new position.
    double min_quality = 0;
    /// Radius of the largest ball in the feasible region (when the LP ran).
    double inradius = 0;
    std::string reason;
  };

  /**
   * Moves @p p to a position where every tet (face, position) of @p star is
   * strictly positive under exact predicates, or says why none exists.
   * Expected failure (a locked point) is a value, never an exception.
   */
  Relocation
  relocate_point(const StarBoundary &star, const Point3 &p, FeasibleRegionSolver &solver,
                 const RelocationOptions &options = {});

  /// The 2D counterpart (paper Fig. 10): moves @p p into the region of a
  /// polygon from which every edge is seen on the left.
  Relocation
  relocate_in_polygon(const std::vector<Point3> &polygon, FeasibleRegionSolver &solver,
                      RegionPoint region_point = RegionPoint::barycentre);
} // namespace intact
