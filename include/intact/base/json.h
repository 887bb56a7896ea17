/**
 * @file
 * JSON text for the reports (mesh_surface.h, the tools' --stats).
 */
#pragma once

#include <string>

namespace intact
{
  /// @p text as a JSON string: quoted, with quotes, backslashes and control characters escaped.
  std::string
  json_string(const std::string &text);
} // namespace intact
