/**
 * @file
 * Where a closed triangle surface is not a manifold: the test a cavity's
 * boundary must pass before the recovery engine meshes it (it meshes
 * manifold shells), in local remeshing (remesh/) and for locked points
 * (recovery/remesh_locked_point.h).
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <vector>

namespace intact
{
  /**
   * The vertices of @p faces (triangles by vertex ids) on an edge of more
   * or fewer than two triangles, or whose triangles make more than one fan
   * around them; sorted, each once.
   */
  std::vector<VertexId>
  pinched_vertices(const std::vector<std::array<VertexId, 3>> &faces);
} // namespace intact
