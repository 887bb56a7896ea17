/**
 * @file
 * The mesh checker every test calls (CGAL's is_valid(), Mmg's standalone
 * checker).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace intact
{
  /// What check_validity() examines beyond the always-on checks.
  struct ValidityOptions
  {
    /**
     * Check the empty-sphere property: across every face between two real
     * tets, the opposite vertex is outside the circumsphere (with the
     * symbolic perturbation of insphere_perturbed()).  Locally Delaunay
     * everywhere plus a convex hull means globally Delaunay.
     */
    bool delaunay = false;
    /// Check that the ghost tets close a convex hull (no reflex hull edge).
    bool convex_hull = false;
    /// How many problems are described in full; all are counted.
    std::size_t max_reported = 20;
    /**
     * Threads the check may use: with 2 or more on a mesh of at least
     * 65,536 tet slots, each half of the slots is checked on its own
     * thread.  The report is the same either way: the halves' problems are
     * listed in slot order.  1 by default, so that a caller inside MPI
     * ranks or a thread pool gets no threads it did not ask for.
     */
    unsigned int threads = 1;
  };

  /// The outcome of check_validity().
  struct ValidityReport
  {
    /// Number of problems found (all of them, not only the described ones).
    std::size_t n_problems = 0;
    /// Human-readable descriptions of the first problems, naming the tets.
    std::vector<std::string> problems;
    std::size_t n_real_tets = 0;
    std::size_t n_ghost_tets = 0;
    std::size_t n_used_vertices = 0;

    bool
    valid() const
    {
      return n_problems == 0;
    }

    /// One line, then one line per described problem.
    std::string
    summary() const;
  };

  /**
   * Checks the invariants of a TetMesh:
   * - every live tet's neighbours are live and reciprocal, and the shared
   *   face has the same three vertices on both sides, in opposite order;
   * - every real tet is strictly positive under exact orient3d;
   * - every ghost has exactly one infinite vertex;
   * - every vertex's incident tet is live and contains it, and every vertex
   *   named by a tet has an incident tet;
   * - optionally, the Delaunay property and the convexity of the hull.
   *
   * It never throws on a broken mesh: it reports.
   */
  ValidityReport
  check_validity(const TetMesh &mesh, const ValidityOptions &options = {});
} // namespace intact
