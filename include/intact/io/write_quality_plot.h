/**
 * @file
 * A picture of a mesh's dihedral angles for people (issue: quality plot):
 * an SVG bar chart of the distribution in one-degree bins, with the
 * paper's Table 1 sharp-angle counts and the worst angle written on it.
 * SVG needs no library and shows in any browser and in Markdown.
 */
#pragma once

#include <intact/geometry/mesh_quality.h>

#include <string>

namespace intact
{
  /// Writes the plot of @p quality to @p path (atomically), titled @p title.
  void
  write_quality_plot(const std::string &path, const QualityStatistics &quality, const std::string &title);

  /**
   * The same picture with two distributions (for instance intact's and
   * TetGen's on one model): bars of @p first, outline of @p second.
   */
  void
  write_quality_plot(const std::string &path, const QualityStatistics &first, const std::string &first_name,
                     const QualityStatistics &second, const std::string &second_name, const std::string &title);
} // namespace intact
