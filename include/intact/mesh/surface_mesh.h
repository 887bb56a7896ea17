/**
 * @file
 * A triangle surface: the input of intact (closed shells, interfaces).
 */
#pragma once

#include <intact/base/types.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace intact
{
  /// A point inside a region and the id that region is to carry (TetGen's
  /// region list; recovery/name_regions.h).
  struct RegionMarker
  {
    Point3 point;
    int id = 1;
    /**
     * Instead of the point, where it is 0 or more: the region on one side
     * of this input triangle, decided exactly (the Gmsh reader names the
     * physical volumes of a .msh file so).  @p point is then only for
     * messages.
     */
    std::int64_t triangle = -1;
    /// With a triangle (a, b, c): +1 for the side where orient3d(a, b, c, x)
    /// is positive (the side its normal (b - a) x (c - a) points to), -1 the other.
    int side = 0;
  };

  /// Points, triangles over them, and one tag per triangle (for example the
  /// physical surface it belongs to).  Orientation is not trusted.
  struct SurfaceMesh
  {
    std::vector<Point3> points;
    std::vector<std::array<VertexId, 3>> triangles;
    std::vector<int> tags;
    /// For messages: the polygon of the input file each triangle comes from
    /// (readers fill it; empty means triangle k is polygon k).
    std::vector<std::uint32_t> polygon_of;
    /// Points inside cells the input itself marks as holes (TetGen's hole
    /// list); the tools add them to RecoveryOptions::holes.
    std::vector<Point3> holes;
    /// Region points of the input (TetGen's region list); the tools add
    /// them to RecoveryOptions::regions.
    std::vector<RegionMarker> regions;
    /// Names of tags, where the input gives them (Gmsh physical names):
    /// the writers give the output's groups these names.
    std::map<int, std::string> tag_names;
    /// Names of region ids, where the input gives them (Gmsh physical
    /// volumes): the .msh writer names the physical volumes so.
    std::map<int, std::string> region_names;
  };
} // namespace intact
