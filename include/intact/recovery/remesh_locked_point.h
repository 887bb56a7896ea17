/**
 * @file
 * The last resort for a locked Steiner point (paper §3, beyond its
 * remedies): mesh its neighbourhood again from scratch with the recovery
 * engine itself.
 *
 * A point stays locked when no position in its star, nor in a grown cavity
 * (unlock_by_restarring()), makes every tet around it positive: the tets
 * around it are fixed by the way suppression connected them.  Its star
 * grown by a few layers across unconstrained faces is a small closed
 * polyhedron bounded by constrained faces and faces of the mesh; meshing
 * that polyhedron anew (Delaunay of its vertices, flips, Steiner points,
 * suppression: recover_boundary()) need not use the point at all, and any
 * Steiner point it adds ends inside.  It is the same step as a cavity of
 * local remeshing (remesh/).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <vector>

namespace intact
{
  /**
   * Replaces the star of @p v, grown by 1 to 5 layers of real tets across
   * unconstrained faces, by a fresh recovery of its boundary, if that
   * succeeds with no flat tet (gamma >= min_relocated_quality), loses no
   * vertex but Steiner points of @p bc (every other one is kept), and
   * fills the same volume.  Otherwise nothing changes.  The vertices that
   * were strictly inside the cavity, @p v among them, leave the mesh
   * (vertex_tet() == invalid_tet) and are listed in @p removed.  Nested
   * calls (inside the recovery of a cavity) are refused.
   */
  bool
  remesh_locked_point(TetMesh &mesh, const BoundaryConstraints &bc, VertexId v, std::vector<VertexId> &removed);
} // namespace intact
