/**
 * @file
 * Back from deal.II: an intact volume mesh (points, tets, regions) from a
 * triangulation of tetrahedra, for instance to remesh it.  Part of the
 * library intact_dealii.
 */
#pragma once

#include <intact/recovery/recover_boundary.h>

#include <deal.II/grid/tria.h>

namespace intact
{
  /**
   * The active cells of @p tria as tets (vertex ids are deal.II's vertex
   * indices, unused vertices included), material ids as regions.  Throws
   * intact::Error naming the cell if one is not a tetrahedron or not
   * strictly positive under exact orientation.
   */
  VolumeMesh
  mesh_from_triangulation(const dealii::Triangulation<3> &tria);
} // namespace intact
