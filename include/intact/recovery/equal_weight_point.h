/**
 * @file
 * The paper's special cases of equal weighting (§3.2.2, Cases I and II):
 * when the 3 or 4 Steiner points of a facet all have the same number of
 * Steiner neighbours, the weighted order cannot choose, and an extra
 * Steiner point P at the barycentre of three of them (a subface they
 * span) is put on the facet first.  Suppressed after them, P takes the
 * place the locked points would have had: Case I ends with P alone locked
 * instead of two points.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <vector>

namespace intact
{
  /**
   * If facet @p facet has 3 or 4 Steiner points of equal weight
   * (steiner_weight()) and three of them span a subface, inserts P at its
   * barycentre (split_face(): 2 tets become 6) and records it in @p bc as a
   * Steiner point of kind extra on the facet, its subfaces included;
   * @p tet_region gets the regions of the new tets.  Returns P, or
   * invalid_vertex (nothing changed) if the case does not apply.
   */
  VertexId
  add_equal_weight_point(TetMesh &mesh, BoundaryConstraints &bc, std::vector<int> &tet_region, std::uint32_t facet,
                         std::vector<TetId> &scratch);
} // namespace intact
