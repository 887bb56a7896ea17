/**
 * @file
 * Where a segment leaves one of its end vertices: shared by the flips of
 * recover_edge_by_flips() and the walk of recover_edge_by_volume_point().
 * Private to the library.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include "mesh/orient_replacing.h"

#include <vector>

namespace intact::internal
{
  /// Where the segment leaves u: a real tet of u's star and the signs of v
  /// against its three faces through u (all >= 0: v is in the tet's cone).
  struct Crossing
  {
    TetId tet = invalid_tet;
    unsigned int face = 0; // opposite u
    int sign[4] = {0, 0, 0, 0};
    unsigned int n_zero = 0;
  };

  /// The tet of @p star (u's star) whose cone from u holds v; invalid_tet if none.
  inline Crossing
  find_crossing(const TetMesh &mesh, const VertexId u, const VertexId v, const std::vector<TetId> &star)
  {
    for (const TetId t : star)
      {
        if (mesh.is_ghost(t))
          continue;
        Crossing c;
        c.tet = t;
        c.face = mesh.local_index(t, u);
        bool inside = true;
        for (unsigned int j = 0; j < 4 && inside; ++j)
          {
            if (j == c.face)
              continue;
            c.sign[j] = orient_replacing(mesh, t, j, mesh.point(v));
            inside = c.sign[j] >= 0;
            c.n_zero += c.sign[j] == 0;
          }
        if (inside)
          return c;
      }
    return {};
  }
} // namespace intact::internal
