/**
 * @file
 * Topological suppression of one boundary Steiner point (paper §3.1.1 for
 * edges, §3.2.1 for facets): the subfaces around the point are replaced by
 * a triangulation of their polygon without it, so the input edge or
 * triangle gets its own pieces back, and the point is joined to the new
 * subfaces by tets that are flat (zero volume) until it is relocated into
 * the interior (§4).
 */
#pragma once

#include <intact/recovery/boundary_constraints.h>

#include <string>
#include <vector>

namespace intact
{
  struct Suppression
  {
    bool done = false;
    /// The point itself and, where the boundary is an interface between
    /// two regions, one copy per further region: each must be relocated
    /// into its own region.
    std::vector<VertexId> points;
    std::string reason;
  };

  /**
   * Suppresses Steiner point @p s (state on_boundary in @p bc).
   *
   * The star of s is split by the constrained faces into sectors.  The
   * exterior sector (ghost tets, after remove_exterior()) is rebuilt on the
   * new subfaces; each domain sector keeps its tets and gains one flat tet
   * per new subface, with s (or a copy of s) as apex.  Every polygon is
   * triangulated by ear clipping with exact 2D orientations in its facet,
   * never with a diagonal that is already a mesh edge.
   *
   * A diagonal the polygon needs may already be an edge through the domain;
   * it is then removed by edge removal first (a valid flip of unconstrained
   * tets), up to @p depth attempts.  Otherwise the mesh is not changed when
   * the point cannot be suppressed (a value, not an exception): the polygon
   * has no admissible triangulation, or an edge it needs cannot be freed.
   */
  Suppression
  suppress_steiner_point(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, VertexId s,
                         std::vector<int> &tet_region, unsigned int depth = 0);
} // namespace intact
