/**
 * @file
 * The topological and metric checks of validate_surface() that need more
 * than one pass over the triangles.  Private to the library.
 */
#pragma once

#include <intact/io/validate_surface.h>
#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/triangle_sides.h>

#include <string>
#include <vector>

namespace intact::internal
{
  /**
   * Vertices where the triangles around meet in more than one fan although
   * every edge there has two triangles (two solids touching at a point, a
   * "bowtie").  At vertices with edges of three or more triangles (region
   * interfaces) nothing is said.  Up to @p max messages; @p n counts all.
   */
  std::vector<SurfaceProblem>
  non_manifold_vertices(const SurfaceMesh &s, const std::vector<TriangleSide> &h, std::size_t max, std::size_t &n);

  /**
   * Pairs of distinct vertices closer than @p relative times the diagonal
   * of the bounding box: kept apart (they are not equal), but the tets
   * between them will be needles.  Up to @p max messages; @p n counts all.
   */
  std::vector<SurfaceProblem>
  near_duplicate_vertices(const SurfaceMesh &s, double relative, std::size_t max, std::size_t &n);

  /**
   * The number of two-triangle edges that both triangles traverse in the
   * same direction (inconsistent orientation), and one of them in @p example.
   */
  std::size_t
  inconsistently_oriented_edges(const std::vector<TriangleSide> &h, std::string &example);
} // namespace intact::internal
