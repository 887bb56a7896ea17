/**
 * @file
 * Edge removal (the n -> 2n - 4 flip): the n tets around an edge are
 * replaced by two tets per triangle of a triangulation of the edge's ring.
 * The 3-2 flip is its n = 3 case and the 4-4 flip its n = 4 case.
 */
#pragma once

#include <intact/mesh/edge_ring.h>
#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/flip_status.h>

#include <array>
#include <vector>

namespace intact
{
  /// What the triangulation of the ring maximises: the worst gamma-quality
  /// (boundary recovery) or the worst dihedral angle in degrees (Step 8).
  enum class QualityMeasure
  {
    gamma,
    min_dihedral,
  };

  struct EdgeRemovalResult
  {
    FlipStatus status;
    /// Tets around the edge before, and tets made (2n - 4) when done.
    unsigned int n_removed = 0;
    std::vector<TetId> tets;
    /// The worst quality of the new tets, in @p measure (when done).
    double min_quality = 0;
  };

  /**
   * Removes local edge @p edge of tet @p t.  Among all triangulations of
   * the ring polygon it takes, by dynamic programming over the ring
   * (O(n^3)), the one whose new tets are all strictly positive (exact
   * orient3d) and whose worst gamma-quality is largest; not_convex if no
   * triangulation gives positive tets.
   *
   * @param min_quality_to_beat  Only flip if the new worst quality is
   *   larger than this (pass the current worst quality to flip only for
   *   improvement; the default accepts any valid result).
   * @param max_ring  Rings larger than this are refused (wrong_configuration).
   * @param mesh_may_be_folded  Set while the mesh holds flat or inverted
   *   tets (§4): ring diagonals that are already mesh edges, and new tets
   *   that would not pair up with the outside, are then refused.  In an embedded mesh they cannot exist, and looking costs
   *   a star search per diagonal.
   * @param keep_clear  A segment being recovered (Step 2): triangulations
   *   that make a face the segment passes through are refused, so that a
   *   flip never adds to what the segment crosses (TetGen's flip
   *   eligibility).  When the segment's end is on the ring, the fan of
   *   triangles from it makes no such face.
   * @param keep_face_clear  Input triangles still to recover: a ring
   *   diagonal (a new edge) that passes through one, or crosses one in its
   *   plane, is refused (passes_through_any()), so that a flip made for
   *   another purpose adds nothing for facet recovery to take away
   *   (remove_segment_point()).
   */
  EdgeRemovalResult
  remove_edge(TetMesh &mesh, TetId t, unsigned int edge, double min_quality_to_beat = -1.0,
              unsigned int max_ring = 16, bool mesh_may_be_folded = false,
              QualityMeasure measure = QualityMeasure::gamma, const std::array<Point3, 2> *keep_clear = nullptr,
              const std::vector<std::array<Point3, 3>> *keep_face_clear = nullptr);

  /**
   * The same for a ring the caller has collected already, complete
   * (collect_edge_ring() without constraints or ghosts in it, as the form
   * above collects it): the optimisation's flips look at each ring's
   * tets before they try to remove its edge, and collecting it twice was
   * a visible part of their time.
   */
  EdgeRemovalResult
  remove_edge(TetMesh &mesh, const EdgeRing &ring, double min_quality_to_beat, bool mesh_may_be_folded,
              QualityMeasure measure, const std::array<Point3, 2> *keep_clear = nullptr,
              const std::vector<std::array<Point3, 3>> *keep_face_clear = nullptr);
} // namespace intact
