/**
 * @file
 * Algorithm 1, Step 9, done as soon as the boundary is conforming (every
 * input triangle a union of constrained subfaces): the mesh splits into
 * cells across the constrained faces; the cell that reaches the ghost tets
 * is the exterior.  Its tets are deleted and the domain's boundary is
 * closed by new ghost tets, so that the Steiner point suppression of Steps
 * 5-8 only ever has to re-tetrahedralize the domain side of the boundary.
 */
#pragma once

#include <intact/recovery/boundary_constraints.h>

#include <string>
#include <vector>

namespace intact
{
  struct RegionAssignment
  {
    /// Cells inside the boundary; region ids run from 1 to n_regions.
    unsigned int n_regions = 0;
    std::size_t n_removed_tets = 0;
    /// Cells removed because a hole point lies in them.
    unsigned int n_holes = 0;
    /// Non-empty if the exterior boundary is not a closed manifold surface.
    std::string problem;
  };

  /**
   * Deletes the exterior cell, and every cell holding one of @p holes (a
   * hole point on the surface is a problem), and sets tet_region[t] (resized to the slot
   * count) to the region of every real tet, 0 for ghosts.  Regions are
   * numbered by the smallest input triangle on their boundary, the cell
   * behind it (on the side its normal points away from) first.
   */
  /**
   * Sets tet_region (resized to the slot count) from the cells of the mesh
   * cut by its constrained faces: 0 for the cell of the ghosts, 1.. for the
   * others, numbered by the smallest input triangle on their boundary, the
   * cell on its negative side first.  Flips and relocations never cross a
   * constrained face, so the numbering is the same before and after them.
   * Returns the number of regions.
   */
  unsigned int
  number_regions(const TetMesh &mesh, const BoundaryConstraints &bc, const SurfaceMesh &surface,
                 std::vector<int> &tet_region);

  RegionAssignment
  remove_exterior(TetMesh &mesh, const BoundaryConstraints &bc, const SurfaceMesh &surface,
                  std::vector<int> &tet_region, const std::vector<Point3> &holes = {});
} // namespace intact
