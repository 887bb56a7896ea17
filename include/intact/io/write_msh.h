/**
 * @file
 * Gmsh MSH 4.1 (ASCII) output of a recovered mesh: one volume entity and
 * physical volume per region, one surface entity and physical surface per
 * input triangle tag, and the triangles between two regions (interfaces)
 * in surface entities of their own, so that solvers can tell them apart.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/recover_boundary.h>

#include <ostream>
#include <string>

namespace intact
{
  /// Writes @p volume with the triangles of @p surface (whose points are
  /// the first points of @p volume) to @p out.
  void
  write_msh(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface);

  /// Writes a MEDIT .mesh file (Triangles with their tag, Tetrahedra with their region).
  void
  write_medit(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface);

  /// Writes to @p path atomically, the format chosen by the extension (.msh, .mesh or .vtu).
  void
  write_volume_mesh(const std::string &path, const VolumeMesh &volume, const SurfaceMesh &surface);
} // namespace intact
