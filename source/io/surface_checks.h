/**
 * @file
 * The topological and metric checks of validate_surface() that need more
 * than one pass over the triangles.  Private to the library.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace intact::internal
{
  /// A side of a triangle, undirected, with its direction and triangle.
  struct HalfEdge
  {
    VertexId low, high;
    bool forward; // the triangle runs low -> high
    std::uint32_t triangle;
    bool
    operator<(const HalfEdge &o) const
    {
      return std::tie(low, high, triangle) < std::tie(o.low, o.high, o.triangle);
    }
  };

  /// Every side of every triangle, sorted by (low, high, triangle): one
  /// sort serves the open-edge, fan and orientation checks.
  std::vector<HalfEdge>
  sorted_half_edges(const SurfaceMesh &s);

  /**
   * Vertices where the triangles around meet in more than one fan although
   * every edge there has two triangles (two solids touching at a point, a
   * "bowtie").  At vertices with edges of three or more triangles (region
   * interfaces) nothing is said.  Up to @p max messages; @p n counts all.
   */
  std::vector<std::string>
  non_manifold_vertices(const SurfaceMesh &s, const std::vector<HalfEdge> &h, std::size_t max, std::size_t &n);

  /**
   * Pairs of distinct vertices closer than @p relative times the diagonal
   * of the bounding box: kept apart (they are not equal), but the tets
   * between them will be needles.  Up to @p max messages; @p n counts all.
   */
  std::vector<std::string>
  near_duplicate_vertices(const SurfaceMesh &s, double relative, std::size_t max, std::size_t &n);

  /**
   * The number of two-triangle edges that both triangles traverse in the
   * same direction (inconsistent orientation), and one of them in @p example.
   */
  std::size_t
  inconsistently_oriented_edges(const std::vector<HalfEdge> &h, std::string &example);
} // namespace intact::internal
