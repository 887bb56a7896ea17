/**
 * @file
 * The traversal of a vertex's star that collect_vertex_star() and the
 * searches of find_simplex.h share.  Private to the library.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include "base/assert.h"

#include <vector>

namespace intact::internal
{
  /**
   * Appends to @p star the tets of @p v's star in breadth-first order
   * across the faces that contain @p v, and stops at the first one for
   * which @p wanted holds: that tet, or invalid_tet once the whole star
   * is listed.  A search for an edge or a face stops after half a star on
   * average.  Uses the mark_a scratch flag and clears it again.
   */
  template <typename Wanted>
  TetId
  search_vertex_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star, const Wanted &wanted)
  {
    const TetId start = mesh.vertex_tet(v);
    Assert(start != invalid_tet, dealii::ExcMessage("vertex is unused"));
    const std::size_t first = star.size();
    star.push_back(start);
    mesh.set_flags(start, mesh.flags(start) | TetMesh::mark_a);
    TetId found = invalid_tet;
    for (std::size_t i = first; i < star.size(); ++i)
      {
        const TetId t = star[i];
        if (wanted(t))
          {
            found = t;
            break;
          }
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (mesh.vertex(t, f) == v)
              continue; // the face opposite v does not contain it
            const TetId u = tet_of(mesh.neighbor(t, f));
            if (mesh.flags(u) & TetMesh::mark_a)
              continue;
            mesh.set_flags(u, mesh.flags(u) | TetMesh::mark_a);
            star.push_back(u);
          }
      }
    for (std::size_t i = first; i < star.size(); ++i)
      mesh.set_flags(star[i], mesh.flags(star[i]) & ~TetMesh::mark_a);
    return found;
  }
} // namespace intact::internal
