/**
 * @file
 * Recovering a missing triangle whose three edges are present, by flips
 * alone (Algorithm 1, step 3; paper §2).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <string>

namespace intact
{
  /// What recover_face_by_flips() did.
  struct FaceRecovery
  {
    enum class Status
    {
      /// The triangle is a face of the mesh (and marked constrained).
      recovered,
      /// No flip made progress: the triangle needs a Steiner point.
      stuck,
      /// One of its edges is missing (recover the edges first).
      missing_edge,
    };
    Status status = Status::stuck;
    unsigned int n_flips = 0;
    std::string reason;
  };

  /**
   * Makes triangle (@p a, @p b, @p c) a face: while it is missing, around
   * each of its edges p-q the tet whose wedge holds the third vertex r has
   * its edge opposite p-q crossing the triangle; that edge is removed by
   * edge removal (n -> 2n - 4).  Constrained faces and edges are never
   * removed.  The recovered face is marked constrained on both sides.
   *
   * @pre the three edges are in the mesh.
   */
  FaceRecovery
  recover_face_by_flips(TetMesh &mesh, VertexId a, VertexId b, VertexId c, unsigned int max_flips = 200);
} // namespace intact
