/**
 * @file
 * The 2-3 flip (paper §2, ref. [26]): two tets sharing a face become three
 * tets around the edge joining their apexes.
 *
 * @code
 *        d                 d
 *       /|\               /|\
 *      / | \             / | \
 *     a--|--c    ->     a--|--c     face abc removed,
 *      \ | /             \ | /      edge de created
 *       \|/               \|/
 *        e                 e
 * @endcode
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/flip_status.h>

#include <array>

namespace intact
{
  // mesh_may_be_folded: set it while the mesh holds flat or inverted tets
  // (Steiner point suppression, paper §4).  The flip then also refuses to
  // make an edge that exists elsewhere, or tets that do not pair up with
  // the outside (cavity_pairs_up): neither can happen in an embedded mesh,
  // and the star search costs, so the recovery flips of Step 3 skip both.
  struct Flip23Result
  {
    FlipStatus status;
    /// The three new tets, around the new edge (when done).
    std::array<TetId, 3> tets{invalid_tet, invalid_tet, invalid_tet};
  };

  /**
   * Replaces the two tets sharing face @p face by three tets around the
   * edge joining their opposite vertices, if that edge crosses the interior
   * of the face (all three new tets strictly positive, exact orient3d).
   * Refuses to remove a constrained face, and does not flip ghosts.
   * Constraint marks of the outer faces and edges are kept.
   *
   * @warning On success the two old tet ids are reused and one is added;
   * other ids are unchanged.
   */
  Flip23Result
  flip_23(TetMesh &mesh, FaceRef face, bool mesh_may_be_folded = false);
} // namespace intact
