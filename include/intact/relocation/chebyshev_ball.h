/**
 * @file
 * The largest ball inside a polyhedron given by half-spaces, by a dense
 * active-set (primal simplex) method of our own in dim + 1 variables.
 *
 * The optimisation (paper Step 8; issue 6) solves one such LP for nearly
 * every vertex it smooths and every cavity it re-makes: tens of thousands
 * of LPs of 3 + 1 variables and a few tens of rows each.  Set up in GLPK,
 * each costs more in GLPK's general machinery (problem object, sparse
 * factorisation, pricing) than in its pivots; a dense 4 x 4 active set
 * needs none of it.  The recovery's relocation (paper §4) keeps GLPK.
 *
 * Nothing combinatorial rests on the answer: every position it gives is
 * checked with exact predicates by the caller (is_valid_position()), so a
 * rounding error costs at most a rejected move.
 */
#pragma once

#include <array>
#include <vector>

namespace intact
{
  /// A half-space n . x >= offset (n need not be unit), in any dimension up to 3.
  struct HalfSpace
  {
    std::array<double, 3> normal;
    double offset;
  };

  /// What chebyshev_ball() found.
  struct ChebyshevBall
  {
    /// The centre; coordinates from @p dim on are 0.
    std::array<double, 3> centre{0, 0, 0};
    /// The radius: negative if the region is empty, NaN if the method did
    /// not reach an optimum (iteration limit or a singular active set).
    double radius = 0;
    /// Active-set steps taken.
    unsigned int steps = 0;
  };

  /**
   * Maximises r subject to n_i . x - |n_i| r >= offset_i over the first
   * @p dim coordinates of x, starting from the point @p start.  The
   * half-spaces must bound the region (a box among them), else the radius
   * is NaN.
   *
   * The method: from (start, r0), r0 the smallest signed distance to a
   * plane, it moves along the projection of the objective onto the
   * null space of the active rows until a plane blocks it, and drops the
   * active row of a positive multiplier when the projection vanishes.
   * Ties go to the lowest index on entering and leaving (Bland's rule), so
   * a degenerate vertex cannot make it cycle and the answer depends only on
   * the input.  Where the optimum is not unique it stops at the first
   * optimal point it reaches.
   */
  ChebyshevBall
  chebyshev_ball(const std::vector<HalfSpace> &h, unsigned int dim, const std::array<double, 3> &start);
} // namespace intact
