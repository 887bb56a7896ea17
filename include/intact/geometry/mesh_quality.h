/**
 * @file
 * Quality statistics of a whole tetrahedral mesh: the figures of the
 * paper's Tables 1 and 2, which intact-mesh --stats and intact-check
 * report and the quality benchmark compares with TetGen's.
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace intact
{
  struct QualityStatistics
  {
    std::size_t tets = 0;
    double gamma_min = 0, gamma_avg = 0;
    double edge_ratio_min = 0, edge_ratio_avg = 0;
    double radius_ratio_min = 0, radius_ratio_avg = 0;
    /// Degrees: the smallest dihedral angle, and the mean over tets of each tet's smallest.
    double dihedral_min = 0, dihedral_min_avg = 0;
    /// The largest dihedral angle, in degrees (flat caps show here).
    double dihedral_max = 0;
    /**
     * Table 1: entry k counts the dihedral angles (six per tet) smaller
     * than 0.3 (k + 1) degrees, so the counts grow with k.
     */
    std::array<std::size_t, 10> sharp_angle_histogram{};
    /// Entry k counts the dihedral angles in [k, k + 1) degrees, k < 180 (for plots).
    std::vector<std::size_t> dihedral_histogram;

    /// The figures as `"key": value` lines of a JSON object, without braces, each line indented by @p indent.
    std::string
    json_fields(const std::string &indent = "  ") const;
  };

  /// Measures every tet of (@p points, @p tets); zeros for an empty mesh.
  QualityStatistics
  measure_quality(const std::vector<Point3> &points, const std::vector<std::array<VertexId, 4>> &tets);
} // namespace intact
