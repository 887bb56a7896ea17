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
} // namespace intact
