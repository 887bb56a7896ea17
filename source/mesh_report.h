// The run report's JSON, private to the library (mesh_surface.h).
#pragma once

#include <intact/mesh_surface.h>

#include <string>

namespace intact::internal
{
  /// The options a run uses, as a JSON object.
  std::string
  options_json(const MeshOptions &options);
} // namespace intact::internal
