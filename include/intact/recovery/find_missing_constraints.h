/**
 * @file
 * Which input edges and triangles a tetrahedralization misses (Algorithm 1,
 * steps 1 and 3 of the paper: the restricted boundary, and what is left to
 * recover), and marking the ones it has as constraints.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>

#include <cstddef>
#include <vector>

namespace intact
{
  /// What find_missing_constraints() found.
  struct MissingConstraints
  {
    std::size_t n_edges = 0;
    std::size_t n_triangles = 0;
    /// Input edges (sorted vertex pairs) that are not edges of the mesh.
    std::vector<std::array<VertexId, 2>> missing_edges;
    /// Indices of input triangles that are not faces of the mesh.
    std::vector<std::size_t> missing_triangles;
  };

  /**
   * Compares the mesh with the input triangles: an edge is present when
   * some tet has both its vertices, a triangle when some tet has all three.
   * If @p mark is true, every present triangle is marked as a constrained
   * face (on both sides) and every present input edge as a constrained edge
   * (in every tet around it), so that later flips keep them.
   *
   * Vertex ids of the surface are vertex ids of the mesh.  Cost: a sort of
   * the input's edges and triangles, then one pass over the tets.
   */
  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface, bool mark);

  /**
   * The same, with the input's edges given: @p sorted_edges holds each
   * edge of the surface once, as (smaller, larger) vertex, in ascending
   * order (BoundaryConstraints::edges).  The recovery has that list
   * already, and sorting the edges again was a third of this call's cost
   * on hammer.obj.
   */
  MissingConstraints
  find_missing_constraints(TetMesh &mesh, const SurfaceMesh &surface,
                           const std::vector<std::array<VertexId, 2>> &sorted_edges, bool mark);
} // namespace intact
