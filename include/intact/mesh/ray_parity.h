/**
 * @file
 * Which side of a closed surface a point is on, by the parity of a ray's
 * crossings, every crossing decided by exact orientation tests: the
 * physical volumes of a Gmsh file and the unused vertices of an input are
 * placed so.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <cstddef>
#include <vector>

namespace intact
{
  /// The outcome of crossing_parity().
  enum class RayParity
  {
    even,
    odd,
    /// The ray grazes an edge or a vertex, or starts or ends on a
    /// triangle's plane where it crosses: cast another.
    degenerate,
  };

  /**
   * The parity of the crossings of segment (@p from, @p to) with the
   * triangles @p triangles of @p surface (all of them if empty), leaving
   * out @p skip.  A triangle in the plane of @p skip that holds @p from is
   * not crossed (the segment starts on @p skip).
   */
  RayParity
  crossing_parity(const SurfaceMesh &surface, const std::vector<std::size_t> &triangles, const Point3 &from,
                  const Point3 &to, std::size_t skip = std::size_t(-1));
} // namespace intact
