/**
 * @file
 * The star of a vertex as the relocation module sees it, for the steps of
 * the optimisation that move one vertex (smooth_vertex(), climb_vertex(),
 * relocate_in_cavity()).
 * Private to the library.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/mesh/vertex_star.h>
#include <intact/relocation/star.h>

#include <optional>
#include <vector>

namespace intact::internal
{
  /// The tets around @p v, in @p star (cleared first), and whether none is a
  /// ghost: a vertex on the hull is never moved.
  inline bool
  collect_interior_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &star)
  {
    star.clear();
    collect_vertex_star(mesh, v, star);
    for (const TetId t : star)
      if (mesh.is_ghost(t))
        return false;
    return true;
  }

  /// The faces opposite @p v of the tets around it (in @p scratch), or none
  /// if a ghost is among them.
  inline std::optional<StarBoundary>
  interior_star(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch)
  {
    if (!collect_interior_star(mesh, v, scratch))
      return std::nullopt;
    StarBoundary star;
    star.faces.reserve(scratch.size());
    for (const TetId t : scratch)
      {
        const auto &fv = tet_numbering::face_vertex[mesh.local_index(t, v)];
        star.faces.push_back({mesh.point(mesh.vertex(t, fv[0])), mesh.point(mesh.vertex(t, fv[1])),
                              mesh.point(mesh.vertex(t, fv[2]))});
      }
    return star;
  }
} // namespace intact::internal
