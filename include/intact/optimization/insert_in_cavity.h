/**
 * @file
 * Point insertion into a cavity chosen by the caller (paper Step 8): the
 * tool for tets that no flip and no smoothing can improve because all
 * their vertices are on the boundary — flat caps lying on two nearly
 * coplanar input triangles, slivers among boundary vertices.  Bowyer–Watson
 * cannot remove those: the cap's circumsphere is huge and on the wrong
 * side, so no point above it is in conflict with it.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/relocation/feasible_region.h>

#include <vector>

namespace intact
{
  /**
   * Replaces the real tets @p cavity (connected, each listed once) by the
   * star of a new vertex at @p p, if p sees every boundary face of the
   * cavity strictly from inside (exact orient3d) and no constrained face
   * or edge would disappear (constrained faces may only bound the cavity;
   * a constrained edge must lie on a boundary face).  Otherwise nothing
   * changes.
   *
   * With @p moved given, no vertex is added: @p moved, a vertex whose
   * whole star is in the cavity and which is on no boundary face, goes to
   * @p p and becomes the apex (a relocation with a larger cavity than the
   * point's own star, for locked Steiner points, paper §3–4).
   *
   * @return the new (or moved) vertex, or invalid_vertex.
   */
  VertexId
  insert_in_cavity(TetMesh &mesh, const std::vector<TetId> &cavity, const Point3 &p,
                   VertexId moved = invalid_vertex);

  /**
   * The cavity of @p seed grown by @p layers layers of real neighbours
   * across unconstrained faces, and the centre of the largest ball in the
   * region that sees each of its boundary faces (one LP).  Empty cavity if
   * it grows beyond @p max_tets or its region is empty, or, with
   * @p only_if_better, if no point can beat the cavity's worst dihedral
   * angle (cone_dihedral_bound(); no LP then).
   */
  struct CavityPoint
  {
    std::vector<TetId> cavity;
    Point3 point{0, 0, 0};
    /// The worst dihedral angle and gamma-quality of the tets the point would make.
    double min_dihedral = 0, min_gamma = 0;
  };
  CavityPoint
  best_cavity_point(TetMesh &mesh, const std::vector<TetId> &seed, unsigned int layers,
                    FeasibleRegionSolver &solver, std::size_t max_tets = 96, bool only_if_better = false);

  /**
   * An upper bound on the smallest dihedral angle (degrees) of any cone
   * from one point over the boundary of @p cavity: half the cavity's
   * interior dihedral angle at its sharpest boundary edge.  At a boundary
   * edge the cone has exactly two tets, whose angles there add up to that
   * interior angle.  Most poor tets next to the boundary sit in such an
   * edge (a sharp crease of the input), and no insertion can help them:
   * the bound says so before the LP is solved.
   */
  double
  cone_dihedral_bound(const TetMesh &mesh, const std::vector<TetId> &cavity);

  /**
   * Removes the poor tet @p t by inserting one point into the cavity of t
   * and its neighbours across unconstrained faces, at the centre of the
   * largest ball in the region from which every boundary face of that
   * cavity is seen (one LP, relocation module), if the new tets' worst
   * dihedral angle beats the old ones'.  If @p t has two or more
   * constrained faces, or @p all_fixed (its four vertices are on the
   * boundary), the star of each of its edges with a dihedral angle of 90
   * degrees or more (and that star with a layer of neighbours) is tried
   * too.  @return the new vertex, or invalid_vertex.
   */
  VertexId
  remove_by_insertion(TetMesh &mesh, TetId t, FeasibleRegionSolver &solver, bool all_fixed = false);
} // namespace intact
