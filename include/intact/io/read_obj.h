/**
 * @file
 * Wavefront OBJ surfaces (v and f records; texture and normal indices,
 * negative relative indices, polygons).  Each group or object (g, o) gets
 * its own tag; other records (vt, vn, s, usemtl, l, ...) are ignored.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /// Reads @p path; throws InputError naming the line and the problem.
  SurfaceMesh
  read_obj(const std::string &path);
} // namespace intact
