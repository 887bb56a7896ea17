/**
 * @file
 * The star of a vertex: all tets incident to it.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Appends to @p star every live tet (real or ghost) that has @p v as a
   * vertex, by a traversal across the faces that contain @p v, starting at
   * its incident tet.  Cost is linear in the size of the star.
   *
   * @pre v is used (vertex_tet(v) != invalid_tet) and the mesh is valid
   * (check_validity()).  Uses the mark_a scratch flag and clears it again.
   */
  void
  collect_vertex_star(TetMesh &mesh, VertexId v, std::vector<TetId> &star);

  /**
   * Replaces vertex @p from by @p to in every tet of its star and moves the
   * incident tet over; @p from becomes unused.  For two vertices with the
   * same coordinates only: geometry is unchanged, only the ids move.
   *
   * @pre to is unused, point(from) == point(to).
   */
  void
  relabel_vertex(TetMesh &mesh, VertexId from, VertexId to);
} // namespace intact
