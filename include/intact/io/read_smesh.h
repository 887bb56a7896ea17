/**
 * @file
 * TetGen's .smesh surface format: a node list (inline; a count of 0 means
 * a separate .node file, read from beside it), polygon facets with an
 * optional boundary marker (the tag), a hole list and a region list.
 * Polygons are triangulated without new vertices, as for OFF.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /// Reads @p path; throws InputError naming the line and the problem.
  SurfaceMesh
  read_smesh(const std::string &path);

  /**
   * TetGen .poly: the same nodes, holes and markers, but each facet is a
   * block — "polygons [holes] [marker]", then one line per polygon — so a
   * facet may be several polygons (each triangulated; together they are
   * the facet).  Facet holes, and polygons of fewer than three corners
   * (segments or points inside a facet), are refused with a message:
   * intact needs every facet to be triangles of its own vertices.
   */
  SurfaceMesh
  read_poly(const std::string &path);
} // namespace intact
