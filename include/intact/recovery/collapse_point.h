/**
 * @file
 * Removing a Steiner point from the mesh altogether by collapsing it onto
 * one of its neighbours: every tet of its star that does not hold the
 * neighbour takes the neighbour in its place, the others vanish.  For a
 * suppressed point that stays locked (paper §3: no move opens all its
 * flat tets) this is often possible even though relocation is not: the
 * neighbour need only see the star's faces that do not contain it.  The
 * boundary gains nothing and loses a Steiner point.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <span>

namespace intact
{
  struct Collapse
  {
    bool done = false;
    VertexId onto = invalid_vertex;
    /// The worst gamma-quality of the tets it made.
    double min_quality = 0;
  };

  /**
   * Removes vertex @p s: its star (and, if that fails, up to @p max_layers
   * more layers of tets across unconstrained faces) is re-tetrahedralized
   * as the cone from one of its boundary vertices, the one giving the best
   * worst quality among those whose tets are all strictly positive under
   * exact orientation and fill the cavity exactly (no face or edge made
   * twice).  Layer 0 is the collapse of s onto a neighbour.  A wider cavity
   * matters when the star itself has no volume: two triangulations of a
   * planar quad, the boundary's and the interior's, with s between them.
   * The cavity may hold no constraint inside, no ghost and no vertex but s.
   * Nothing changes when no cone qualifies.  With @p min_quality_to_beat
   * the cone's worst gamma-quality must also exceed it (the optimisation
   * removes a trapped interior vertex only when that improves its star).
   * With @p onto not empty, only cones from those vertices are judged (a
   * point on a split input edge goes onto one of the edge's ends, and the
   * edge comes back whole: remove_segment_point()).
   */
  Collapse
  collapse_point(TetMesh &mesh, VertexId s, unsigned int max_layers = 2, double min_quality_to_beat = 0,
                 std::span<const VertexId> onto = {});
} // namespace intact
