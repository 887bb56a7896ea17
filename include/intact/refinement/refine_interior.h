/**
 * @file
 * Interior Delaunay refinement (the paper's Step 6): points are inserted
 * inside the domain until every tet meets a radius-edge bound and,
 * optionally, a size, and never on the boundary, which stays exactly the
 * input.
 */
#pragma once

#include <intact/refinement/domain_mesh.h>

#include <cstddef>
#include <functional>

namespace intact
{
  struct RefinementOptions
  {
    /// A tet is bad when circumradius / shortest edge exceeds this (TetGen's -q).
    double radius_edge_bound = 1.5;
    /// A tet whose smallest dihedral angle (degrees) is below this is bad too (slivers); 0 turns it off.
    double sliver_bound = 10.0;
    /// Target edge length; 0 grades the size from the boundary edges instead.
    double size = 0;
    /**
     * A point is not inserted closer than this fraction of the local size
     * to a vertex near it.  This is what makes the refinement terminate on
     * every input, small input angles included: the inserted points are
     * packed no denser than the size field allows.
     */
    double min_spacing = 0.45;
    /// Hard limit on inserted points; 0 means 20 times the initial vertices plus what the size asks for.
    std::size_t max_points = 0;
    /// Called now and then with (points inserted, bad tets waiting).
    std::function<void(std::size_t, std::size_t)> progress;
  };

  struct RefinementReport
  {
    std::size_t inserted = 0;
    /// Bad tets left as they are, by reason: every candidate point lay
    /// beyond or too near the boundary, or too near a vertex.
    std::size_t rejected_boundary = 0, rejected_spacing = 0;
    std::size_t passes = 0;
    bool point_limit_reached = false;
  };

  /**
   * Refines @p domain in place.  A bad tet gets its circumcentre, or, when
   * that lies beyond a constrained face or inside the diametral ball of one
   * (TetGen would split that face; intact may not), a point on the way
   * from its centroid to the circumcentre.  The point is located by a walk
   * that never crosses a constrained face and inserted by the constrained
   * Bowyer–Watson insertion of the delaunay module.  Deterministic: bad
   * tets are taken in slot order, pass after pass.
   */
  RefinementReport
  refine_interior(DomainMesh &domain, const RefinementOptions &options = {});
} // namespace intact
