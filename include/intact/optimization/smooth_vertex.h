/**
 * @file
 * Smoothing of one interior vertex (the paper's §4.3 smart Laplacian, used
 * here for quality rather than for validity).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Moves vertex @p v toward the centroid of its star's vertices if that
   * strictly raises the worst gamma-quality of the star and keeps every
   * tet strictly positive (exact orient3d).  A vertex with a ghost in its
   * star (on the hull) is never moved; the caller keeps boundary vertices
   * out.  @p scratch holds the star.
   *
   * @return whether the vertex moved.
   */
  bool
  smooth_vertex(TetMesh &mesh, VertexId v, std::vector<TetId> &scratch);
} // namespace intact
