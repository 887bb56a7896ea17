// The run report's JSON, private to the library (mesh_surface.h).
#pragma once

#include <intact/mesh_surface.h>

#include <string>

namespace intact::internal
{
  /// @p text as a JSON string, quoted and escaped.
  std::string
  json_string(const std::string &text);

  /// The options a run uses, as a JSON object.
  std::string
  options_json(const MeshOptions &options);
} // namespace intact::internal
