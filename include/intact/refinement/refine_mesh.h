/**
 * @file
 * The paper's Steps 6 and 8 after boundary recovery: interior refinement,
 * then optimisation, on a recovered mesh, with the boundary kept exactly.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/volume_mesh.h>
#include <intact/optimization/optimize_mesh.h>
#include <intact/refinement/refine_interior.h>

namespace intact
{
  struct MeshRefinementOptions
  {
    RefinementOptions refinement;
    OptimizationOptions optimization;
  };

  struct MeshRefinementReport
  {
    RefinementReport refinement;
    OptimizationReport optimization;
    double seconds_refinement = 0, seconds_optimization = 0;
  };

  /**
   * Refines and optimises @p volume, a mesh of @p surface's domain with the
   * input points first (recover_boundary()'s output), in place.  On return
   * the input points keep their indices and positions, every input
   * triangle is still a face, no new vertex is on the boundary and each tet
   * keeps the region of the side it lies on.
   */
  MeshRefinementReport
  refine_mesh(const SurfaceMesh &surface, VolumeMesh &volume, const MeshRefinementOptions &options = {});
} // namespace intact
