/**
 * @file
 * Removing a vertex from the mesh by flips: the edges at it are removed
 * one at a time, each taking a vertex out of its star, until the star is
 * the cone from one of its vertices and the vertex collapses onto it.
 * This is TetGen's removal of a Steiner point by reducing its edges; here
 * it frees the points that split input edges before the facets are
 * recovered (remove_segment_point()).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <array>
#include <span>
#include <vector>

namespace intact
{
  struct VertexRemoval
  {
    bool done = false;
    /// The vertex it collapsed onto.
    VertexId onto = invalid_vertex;
    /// Edges at the vertex removed by edge removal on the way.
    unsigned int edge_removals = 0;
  };

  /**
   * Removes vertex @p s: collapse_point() of its star alone (no wider
   * layers: they are for stars with no volume, and tried after every edge
   * removal they cost 0.7 s of cheese.off's 4.7 s), onto one of @p onto
   * if it is not empty; while no cone qualifies, an unconstrained
   * edge s-x (x not in @p onto) goes by edge removal, and the collapse is
   * tried again, at most @p max_edge_removals times.  With @p keep_clear,
   * no edge removal makes an edge through one of those triangles.  When s
   * cannot go the mesh is as it was, bit for bit (TetMesh's journal), and
   * the result says so.
   *
   * @pre the mesh is embedded (no flat or inverted tet).
   */
  VertexRemoval
  remove_vertex_by_flips(TetMesh &mesh, VertexId s, std::span<const VertexId> onto,
                         const std::vector<std::array<Point3, 3>> *keep_clear, unsigned int max_edge_removals = 32);
} // namespace intact
