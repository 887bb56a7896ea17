/**
 * @file
 * VTK XML unstructured grid (.vtu, ASCII) output for ParaView: the tets
 * with cell data region, gamma-quality and smallest dihedral angle, so
 * that poor elements can be found by a threshold filter.
 */
#pragma once

#include <intact/mesh/volume_mesh.h>

#include <ostream>

namespace intact
{
  void
  write_vtu(std::ostream &out, const VolumeMesh &volume);
} // namespace intact
