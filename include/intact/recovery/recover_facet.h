/**
 * @file
 * Recovery of one input triangle whose edges are all present (as chains of
 * subsegments), with Steiner points on the triangle where flips were not
 * enough: Algorithm 1, Step 4, for facets (paper §3).
 */
#pragma once

#include <intact/delaunay/insert_point.h>
#include <intact/recovery/boundary_constraints.h>

#include <string>

namespace intact
{
  struct FacetRecovery
  {
    bool recovered = false;
    /// Face Steiner points this call inserted.
    unsigned int n_steiner = 0;
    /// Subfaces the triangle is made of now (1 if it is a face itself).
    unsigned int n_subfaces = 0;
    std::string reason;
  };

  /**
   * Makes triangle @p facet of @p surface a union of mesh faces and marks
   * them constrained (and records them in @p bc).
   *
   * The subfaces are found from the mesh itself: starting from the
   * subsegments of the triangle's edges, each open edge takes the mesh face
   * on its inner side whose third vertex is one of the triangle's points
   * (corners, edge Steiner points, its own face Steiner points).  Where no
   * such face exists, some mesh edge crosses the triangle there; the point
   * where it crosses becomes a face Steiner point, inserted without
   * crossing any recovered constraint, and the search starts again.
   *
   * All the triangle's edge chains must be present and constrained.
   * Fails (a value, not an exception) after @p max_steiner points or when
   * no crossing point can be inserted.
   */
  FacetRecovery
  recover_facet(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, std::uint32_t facet,
                InsertWorkspace &workspace, unsigned int max_steiner = 64);
} // namespace intact
