/**
 * @file
 * Delaunay tetrahedralization of a point set (the paper's Algorithm 1,
 * step 2: Bowyer–Watson on the boundary points).
 */
#pragma once

#include <intact/base/exceptions.h>
#include <intact/mesh/tet_mesh.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace intact
{
  /// What to do with points whose coordinates repeat exactly.
  enum class DuplicatePolicy
  {
    /// Keep the first occurrence (lowest index); the others stay unused
    /// vertices and are listed in DelaunayResult::duplicates.
    merge,
    /// Throw DuplicatePointError listing every duplicate.
    reject,
  };

  /// Options of delaunay_tetrahedralize().
  struct DelaunayOptions
  {
    DuplicatePolicy duplicates = DuplicatePolicy::merge;
    /// Insert in BRIO/Hilbert order (the fast default); false inserts in
    /// input order, for tests of order independence.
    bool spatial_sort = true;
    /// Called every few tens of thousands of points with (inserted, total).
    std::function<void(std::size_t, std::size_t)> progress;
  };

  /// The result of delaunay_tetrahedralize().
  struct DelaunayResult
  {
    /// Vertex i is input point i; the convex hull is closed by ghost tets.
    TetMesh mesh;
    /// Exact duplicates found (with DuplicatePolicy::merge), by input index.
    std::vector<DuplicatePoint> duplicates;
    /// Work done, summed over all insertions (cavity sizes, walk lengths).
    std::size_t n_tets_removed = 0;
    std::size_t n_tets_created = 0;
    std::size_t n_walk_steps = 0;
  };

  /**
   * The Delaunay tetrahedralization of @p points.  Ties (cospherical,
   * coplanar points) are broken by the symbolic perturbation of
   * insphere_perturbed(), so the result is unique, valid on fully
   * degenerate input, and independent of the insertion order.
   *
   * @throws InvalidPointError for the first NaN or infinite coordinate;
   * DuplicatePointError for exact duplicates under DuplicatePolicy::reject;
   * DegenerateInputError when the points span no volume.
   */
  DelaunayResult
  delaunay_tetrahedralize(const std::vector<Point3> &points, const DelaunayOptions &options = {});
} // namespace intact
