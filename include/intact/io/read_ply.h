/**
 * @file
 * PLY surfaces (Stanford polygon format), ASCII and binary of either byte
 * order.  The vertex element's x, y, z are read whatever their numeric
 * type; other vertex properties (normals, colours) and other elements are
 * skipped; the face element's vertex_indices (or vertex_index) list is
 * triangulated when it is a planar polygon (triangulate_polygon()).  Tags
 * are 0.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /// Reads @p path; throws InputError naming the header line, or the element and its index in the body.
  SurfaceMesh
  read_ply(const std::string &path);
} // namespace intact
