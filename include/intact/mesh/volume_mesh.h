/**
 * @file
 * The plain output of the pipeline: what the writers, intact-check and the
 * deal.II hand-off read.
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <vector>

namespace intact
{
  /// The output: points (the input points first, same indices), positive tets, a region per tet.
  struct VolumeMesh
  {
    std::vector<Point3> points;
    std::vector<std::array<VertexId, 4>> tets;
    std::vector<int> regions;
  };
} // namespace intact
