/**
 * @file
 * The triangles of a surface by their smallest vertex, in sorted runs
 * (compressed rows): finding a triangle from its three vertices is a short
 * scan of one vertex's run, where a hash map costs a cache miss each.
 * find_missing_constraints() and the Gmsh writer look up every face of
 * every tet of a mesh.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <cstdint>
#include <vector>

namespace intact
{
  class TriangleIndex
  {
  public:
    explicit TriangleIndex(const SurfaceMesh &surface);

    /// The input triangle with these sorted vertices (its first copy if it is repeated), or -1.
    std::int64_t
    find(const FaceKey &k) const
    {
      if (k[2] >= start.size() - 1)
        return -1; // a vertex that is not the surface's
      for (std::uint32_t i = start[k[0]]; i < start[k[0] + 1]; ++i)
        if (others[i][0] == k[1] && others[i][1] == k[2])
          return triangle[i];
      return -1;
    }

  private:
    /// Row of vertex v: [start[v], start[v + 1]).
    std::vector<std::uint32_t> start;
    /// Per entry: the triangle's two larger vertices, and the triangle.
    std::vector<std::array<VertexId, 2>> others;
    std::vector<std::uint32_t> triangle;
  };
} // namespace intact
