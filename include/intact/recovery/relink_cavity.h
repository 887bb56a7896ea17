/**
 * @file
 * Gluing freshly made tets into the hole left by the ones they replace:
 * the common last step of every flip.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Links @p new_tets to each other and to the @p outside faces (the faces
   * of the surrounding tets that looked into the removed tets), matching
   * faces by their vertex sets, and carries the constraint marks recorded
   * in @p constrained_faces (sorted vertex triples) and
   * @p constrained_edges (sorted vertex pairs) over to the new tets.  Also
   * points every vertex of the new tets at one of them.
   *
   * Cost is quadratic in the (small) number of faces involved.
   *
   * @pre every face of a new tet matches exactly one other new tet face or
   * one outside face.
   */
  void
  relink_cavity(TetMesh &mesh, const std::vector<TetId> &new_tets, const std::vector<FaceRef> &outside,
                const std::vector<std::array<VertexId, 3>> &constrained_faces,
                const std::vector<std::array<VertexId, 2>> &constrained_edges);

  /**
   * Records the constraint marks of @p tets (faces as sorted triples, edges
   * as sorted pairs) and their outside faces, before the tets are
   * replaced.
   */
  /**
   * Would @p fresh (new tets, by vertices) fill the cavity whose outside
   * faces are @p outside: does every face key occur exactly twice, at most
   * once on the outside?  Always true in an embedded mesh; next to flat or
   * inverted tets (Steiner point suppression, §4) a flip can fail it, and
   * is then refused before anything changes.
   */
  bool
  cavity_pairs_up(const TetMesh &mesh, const std::vector<std::array<VertexId, 4>> &fresh,
                  const std::vector<FaceRef> &outside);

  void
  record_cavity(const TetMesh &mesh, const std::vector<TetId> &tets, std::vector<FaceRef> &outside,
                std::vector<std::array<VertexId, 3>> &constrained_faces,
                std::vector<std::array<VertexId, 2>> &constrained_edges);

  /**
   * Replaces the tets @p cavity by tets with the vertices @p fresh, then
   * relink_cavity() with what record_cavity() recorded.  With
   * @p reuse_slots the first slots are reused (flags cleared), more are
   * created and the rest deleted; without, all are deleted first and the
   * new ones created (they take the freed slots in the free list's order).
   * Returns the new tets.  @pre cavity_pairs_up(mesh, fresh, outside).
   */
  std::vector<TetId>
  replace_cavity(TetMesh &mesh, const std::vector<TetId> &cavity, const std::vector<std::array<VertexId, 4>> &fresh,
                 const std::vector<FaceRef> &outside, const std::vector<std::array<VertexId, 3>> &constrained_faces,
                 const std::vector<std::array<VertexId, 2>> &constrained_edges, bool reuse_slots = true);
} // namespace intact
