/**
 * @file
 * Where a segment leaves one of its end vertices: shared by the flips of
 * recover_edge_by_flips() and the walk of recover_edge_by_volume_point().
 * Private to the library.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include "mesh/orient_replacing.h"

#include <intact/geometry/predicates.h>
#include <intact/mesh/vertex_star.h>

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

  /// Does the line through u and v pass through the closed triangle (a, b, c)?
  inline bool
  line_through_triangle(const Point3 &u, const Point3 &v, const Point3 &a, const Point3 &b, const Point3 &c)
  {
    const int s1 = orient3d(u, v, a, b), s2 = orient3d(u, v, b, c), s3 = orient3d(u, v, c, a);
    return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  }

  /**
   * The real tets that segment u-v crosses on leaving u, in order, at most
   * @p n, each with the face it leaves by (4 for the last).  The walk
   * stops where the segment runs into an edge or a vertex of the mesh, or
   * reaches v.
   */
  inline std::vector<std::pair<TetId, unsigned int>>
  walk_segment(TetMesh &mesh, const VertexId u, const VertexId v, const std::size_t n)
  {
    std::vector<TetId> star;
    std::vector<std::pair<TetId, unsigned int>> tets;
    collect_vertex_star(mesh, u, star);
    const Crossing c = find_crossing(mesh, u, v, star);
    if (c.tet == invalid_tet)
      return tets;
    if (c.n_zero > 0)
      {
        tets.emplace_back(c.tet, 4);
        return tets;
      }
    tets.emplace_back(c.tet, c.face);
    const Point3 &pu = mesh.point(u), &pv = mesh.point(v);
    FaceRef entry = mesh.neighbor(c.tet, c.face);
    while (tets.size() < n)
      {
        const TetId t = tet_of(entry);
        if (mesh.is_ghost(t))
          break;
        const VertexId *w = mesh.vertices(t);
        unsigned int exit = 4;
        if (w[0] != v && w[1] != v && w[2] != v && w[3] != v)
          for (unsigned int f = 0; f < 4 && exit == 4; ++f)
            {
              if (f == face_of(entry) || orient_replacing(mesh, t, f, pv) >= 0)
                continue; // v is not beyond face f
              const auto &fv = tet_numbering::face_vertex[f];
              if (line_through_triangle(pu, pv, mesh.point(w[fv[0]]), mesh.point(w[fv[1]]), mesh.point(w[fv[2]])))
                exit = f;
            }
        tets.emplace_back(t, exit);
        if (exit == 4)
          break;
        entry = mesh.neighbor(t, exit);
      }
    return tets;
  }
} // namespace intact::internal
