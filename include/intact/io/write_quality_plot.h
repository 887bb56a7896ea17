/**
 * @file
 * A picture of a mesh's dihedral angles for people: a bar chart of the
 * distribution in one-degree bins, with the paper's Table 1 sharp-angle
 * counts and the worst angle written on it, as SVG or PNG by the path's
 * extension.  Neither needs a library: SVG shows in any browser and in
 * Markdown, PNG (its text in a 5 x 7 bitmap font, in capitals) where SVG
 * does not.
 */
#pragma once

#include <intact/geometry/mesh_quality.h>

#include <string>

namespace intact
{
  /// Writes the plot of @p quality to @p path (atomically; .svg or .png,
  /// any other extension throws intact::Error), titled @p title.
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
