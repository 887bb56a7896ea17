/**
 * @file
 * Region ids chosen by the user: TetGen's region points ("index x y z
 * attribute" in .poly/.smesh, `--region` on the command line).  Without
 * them the regions of a recovered mesh are numbered 1, 2, ... by the
 * smallest input triangle on their boundary (remove_exterior.h), which is
 * deterministic but says nothing about which region is the fluid; a solver
 * that sets material parameters by material_id needs the ids it chose.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/volume_mesh.h>

#include <vector>

namespace intact
{
  /**
   * Gives the region holding each of @p points its id; regions no point
   * names keep their order and are numbered after the largest given id
   * (so no two regions share an id by accident; two points may give two
   * regions the same id on purpose).
   *
   * Throws RegionMarkerError, naming the point, when an id is below 1 (0
   * means "no region" to the writers), when a point lies outside the mesh
   * or in a hole, when it lies on an input triangle (exactly: it names no
   * single region), or when two points in one region give it different ids.
   */
  void
  name_regions(VolumeMesh &mesh, const SurfaceMesh &surface, const std::vector<RegionMarker> &points);
} // namespace intact
