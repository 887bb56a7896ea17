/**
 * @file
 * Two climbs for one: a free vertex that cannot raise its star alone
 * (climb_vertex()) because the next poorest tets of its star hold it where
 * it is, climbs after a free neighbour in those tets has climbed.  For the
 * last step of the optimisation (raise_worst_tets(), the paper's Step 8
 * objective: the worst dihedral angle).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Free vertex @p u (id >= @p n_fixed) of tet @p t, the poorest of its
   * star: the free vertices of the three poorest tets of u's star after t,
   * in that order, each climb (climb_vertex()) and then u; the first pair
   * of climbs that both succeed and leave every tet of the two stars above
   * t's smallest dihedral angle is kept, and every other try is undone
   * (the mesh's journal).  Where t is the mesh's poorest tet the second
   * condition follows from the first: each climb raises its own star's
   * worst angle, which was at least t's.
   *
   * @return whether it moved the two vertices; @p changed then holds the
   * tets of both stars, sorted, else nothing of use.
   */
  bool
  climb_after_neighbour(TetMesh &mesh, VertexId u, TetId t, VertexId n_fixed, std::vector<TetId> &changed);
} // namespace intact
