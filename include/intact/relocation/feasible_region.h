/**
 * @file
 * The feasible region of a point to relocate, by linear programming with
 * GLPK or with chebyshev_ball() (paper §4.1–§4.2, eqs. 4.1–4.4).
 */
#pragma once

#include <intact/relocation/chebyshev_ball.h>
#include <intact/relocation/star.h>

#include <memory>
#include <string>
#include <vector>

namespace intact
{
  /// What FeasibleRegionSolver found.
  struct FeasibleRegion
  {
    enum class Status
    {
      /// The region has an interior: the point can be relocated.
      interior,
      /// The region is empty or flat (a plane, a line, a point): the point
      /// is locked in the paper's sense.
      locked,
      /// The star itself is unusable (a face of zero area), named in `reason`.
      degenerate,
    };
    Status status = Status::locked;
    std::string reason;
    /**
     * The centre of the largest ball inside the region (one LP: maximise r
     * subject to n_i . x - |n_i| r >= n_i . a_i).  Its distance to every
     * face plane is at least `inradius`, so it is the most robust point to
     * move to.
     */
    Point3 chebyshev_centre{0, 0, 0};
    double inradius = 0;
    /// The vertices of the region (only when asked for): the paper takes
    /// their barycentre.
    std::vector<Point3> vertices;
  };

  /**
   * Solves the relocation LPs.  With Method::glpk it keeps one GLPK problem
   * object alive between calls (creating one costs more than solving a
   * small LP), so use one solver per thread; GLPK's terminal output is
   * switched off.  Method::active_set makes no GLPK object.
   *
   * Coordinates are translated and scaled to the star's bounding box
   * before the LP, so stars from 1e-9 to 1e9 in size solve alike.  The
   * region is always intersected with a box (the star's box grown by its
   * size, and the caller's box if any), so the LP is bounded.
   */
  class FeasibleRegionSolver
  {
  public:
    /// Which solver takes the Chebyshev LP.
    enum class Method
    {
      /// GLPK's dual simplex: the relocation of the recovery (paper §4).
      glpk,
      /// chebyshev_ball(), several times faster on these small LPs: the
      /// optimisation's smoothing and cavities (doc/quality.md, session 15).
      active_set,
    };

    explicit FeasibleRegionSolver(Method method = Method::glpk);
    ~FeasibleRegionSolver();
    FeasibleRegionSolver(const FeasibleRegionSolver &) = delete;
    FeasibleRegionSolver &
    operator=(const FeasibleRegionSolver &) = delete;

    /// The feasible region of a point in @p star; its vertices if @p with_vertices.
    FeasibleRegion
    solve(const StarBoundary &star, bool with_vertices);

    /**
     * The 2D version (paper §4.1, Fig. 10): the region where a point sees
     * every edge of a polygon on its left, i.e. orient2d(v_i, v_i+1, x) > 0.
     * Uses the x and y coordinates of the points; z is ignored.
     */
    FeasibleRegion
    solve_polygon(const std::vector<Point3> &polygon, bool with_vertices);

  private:
    /// Maximises r subject to n_i . x - |n_i| r >= offset_i and the box;
    /// returns (x, r) in the LP's coordinates, r = NaN if the solver failed.
    std::pair<std::array<double, 3>, double>
    chebyshev(const std::vector<HalfSpace> &h, unsigned int dim, const std::array<double, 3> &lo,
              const std::array<double, 3> &hi);

    Method method;
    struct Glpk;
    std::unique_ptr<Glpk> glpk;
  };
} // namespace intact
