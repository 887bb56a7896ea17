/**
 * @file
 * Point location in a finished volume mesh: which tet holds a point, and
 * where in it.  Used to carry a field from an old mesh to a new one
 * (dealii/transfer_field.h) after local remeshing (remesh/).
 *
 * Why not deal.II's point search: in 9.4.1 it tests the unit cube instead
 * of the simplex and returns wrong tets (../shared/notes/dependencies.md).
 * Why not a walk (delaunay/locate_point.h): a remeshed domain is not
 * convex, and a walk through it can leave the domain before it arrives.
 * A uniform grid of tet bounding boxes needs neither; the inside test is
 * exact (orient3d), only the barycentric coordinates are rounded.
 */
#pragma once

#include <intact/mesh/volume_mesh.h>

#include <array>
#include <vector>

namespace intact
{
  /// Where a point lies in a mesh.
  struct MeshLocation
  {
    /// The tet (its index in VolumeMesh::tets); invalid_tet for an empty mesh.
    TetId tet = invalid_tet;
    /// Barycentric coordinates of the point, or for a point outside the
    /// mesh of its closest point in @ref tet; they sum to 1, each in [0, 1].
    std::array<double, 4> barycentric{};
    /// True when the point is in the closed tet under exact predicates.
    bool inside = false;
    /// Distance from the point to the tet (0 when inside).
    double distance = 0;
  };

  /**
   * A grid over the tets of a mesh, built once in O(tets), then queried.
   * The mesh must outlive the locator and stay unchanged.
   */
  class TetLocator
  {
  public:
    explicit TetLocator(const VolumeMesh &mesh);

    /**
     * The tet of lowest index that contains @p p, or if none does, the
     * tet nearest to @p p (lowest index among equals) with the
     * coordinates of the closest point.  Deterministic.
     */
    MeshLocation
    locate(const Point3 &p) const;

  private:
    const VolumeMesh &mesh_;
    Point3 origin_{};
    double cell_size_ = 1;
    std::array<int, 3> cells_{};
    std::vector<std::uint32_t> offsets_; // CSR over grid cells
    std::vector<TetId> entries_;

    std::array<int, 3>
    cell_of(const Point3 &p) const;
    std::size_t
    index(int i, int j, int k) const;
    /// Closest point of tet @p t to @p p, as coordinates; the distance squared.
    double
    closest_in_tet(TetId t, const Point3 &p, std::array<double, 4> &barycentric) const;
  };
} // namespace intact
