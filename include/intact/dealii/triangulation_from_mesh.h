/**
 * @file
 * The hand-off to deal.II: a dealii::Triangulation<3> of tetrahedra from a
 * mesh intact made.  This header, unlike the core's, includes deal.II: it
 * belongs to the separate library intact_dealii.
 *
 * deal.II 9.4.1 pitfalls this respects (../shared/notes/dependencies.md):
 * cells are CellData<3>(4) (the default is a hexahedron); orientation is
 * not checked by deal.II, so every tet must already be positive (intact's
 * are, under exact predicates); a boundary id on an internal face throws,
 * so interface triangles get none: they are the faces whose two cells have
 * different material ids.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/recover_boundary.h>

#include <deal.II/grid/tria.h>

namespace intact
{
  /**
   * Fills @p tria (which must be empty) with the tets of @p volume.  Each
   * cell's material id is its region; each boundary face (an input
   * triangle with a tet on one side only) gets the triangle's tag from
   * @p surface as boundary id.  Throws intact::Error naming the triangle if
   * a tag does not fit a boundary id (a negative tag), or a region a material id.
   */
  void
  triangulation_from_mesh(const VolumeMesh &volume, const SurfaceMesh &surface, dealii::Triangulation<3> &tria);
} // namespace intact
