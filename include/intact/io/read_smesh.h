/**
 * @file
 * TetGen's .smesh surface format: a node list (inline; a count of 0 means
 * a separate .node file, read from beside it), polygon facets with an
 * optional boundary marker (the tag), a hole list and a region list
 * ("index x y z id [volume]": the region holding the point gets the id).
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
   * TetGen .poly: the same nodes, holes, regions and markers, but each
   * facet is a block: "polygons [holes] [marker]", one line per polygon
   * (a loop, a segment of 2 corners or a point of 1), then one line per
   * facet hole point.  A facet of one loop is ear-clipped as in .smesh;
   * any other facet is triangulated as TetGen does (triangulate_facet()):
   * loops inside loops are holes where a hole point says so, segments and
   * points become edges and vertices, and nothing is added.
   */
  SurfaceMesh
  read_poly(const std::string &path);
} // namespace intact
