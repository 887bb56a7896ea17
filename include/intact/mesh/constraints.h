/**
 * @file
 * Constraint marks on faces and edges (the flag bits of TetMesh).
 *
 * Convention: a constrained face is marked in both tets that share it, and
 * a constrained edge in every tet around it, so a test needs no walk.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

namespace intact
{
  inline bool
  is_face_constrained(const TetMesh &mesh, const FaceRef r)
  {
    return (mesh.flags(tet_of(r)) & (TetMesh::constrained_face_0 << face_of(r))) != 0;
  }

  /// Marks face @p r on both of its sides.
  inline void
  set_face_constrained(TetMesh &mesh, const FaceRef r)
  {
    for (const FaceRef side : {r, mesh.opposite(r)})
      mesh.set_flags(tet_of(side), mesh.flags(tet_of(side)) | (TetMesh::constrained_face_0 << face_of(side)));
  }

  /// Local edge (0..5) of @p t joining local vertices @p i and @p j (i != j).
  inline unsigned int
  local_edge(unsigned int i, unsigned int j)
  {
    if (i > j)
      std::swap(i, j);
    constexpr unsigned int table[4][4] = {{9, 0, 1, 2}, {0, 9, 3, 4}, {1, 3, 9, 5}, {2, 4, 5, 9}};
    return table[i][j];
  }

  inline bool
  is_edge_constrained(const TetMesh &mesh, const TetId t, const unsigned int edge)
  {
    return (mesh.flags(t) & (TetMesh::constrained_edge_0 << edge)) != 0;
  }
} // namespace intact
