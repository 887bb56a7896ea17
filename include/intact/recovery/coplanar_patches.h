/**
 * @file
 * The patches that recover_patch_by_cavity() takes: missing input
 * triangles of one plane, joined across their missing edges.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>

#include <cstddef>
#include <vector>

namespace intact
{
  /**
   * The missing triangles @p missing grouped into patches for
   * recover_patch_by_cavity(): two are in one patch when they share an
   * edge that is missing from @p mesh and lie in one plane (exact test).
   * A shared edge that is present splits a planar region into smaller,
   * independent cavities.  Deterministic: patches are ordered by their
   * smallest triangle, and each lists its triangles in increasing order.
   */
  std::vector<std::vector<std::size_t>>
  coplanar_patches(TetMesh &mesh, const SurfaceMesh &surface, const std::vector<std::size_t> &missing);
} // namespace intact
