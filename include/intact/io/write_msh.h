/**
 * @file
 * Gmsh MSH 4.1 (ASCII) output of a recovered mesh, made to be read by
 * deal.II's GridIn::read_msh() as it is:
 * - one volume entity and physical volume per region, numbered by the
 *   region id (deal.II's material id), named region_ID unless
 *   MshOptions::region_names names it;
 * - the boundary triangles, in one surface entity per input tag; a
 *   positive tag is the physical surface of that number (deal.II's
 *   boundary id) with the input's name for it (surface_TAG where the
 *   input has none: deal.II's file-name reader takes an unnamed group's
 *   id as 0), and tag 0 (the untagged
 *   default) or below lies in an entity of no physical group, which
 *   deal.II reads as boundary id 0;
 * - the triangles between two regions (interfaces) only on request
 *   (MshOptions::interface_elements): deal.II refuses a file that gives an
 *   internal face a boundary id, while Gmsh, FEniCS and meshio users want
 *   them.  They then come in entities of their own, in the physical
 *   surface of their input tag.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/recover_boundary.h>

#include <map>
#include <ostream>
#include <string>

namespace intact
{
  /// What goes into a .msh file besides the tets and the boundary.
  struct MshOptions
  {
    /// Also the interface triangles (see the file comment).
    bool interface_elements = false;
    /// Names of the physical volumes, by region id; by default the
    /// surface's region_names, else region_ID.
    std::map<int, std::string> region_names;
  };

  /// Writes @p volume with the triangles of @p surface (whose points are
  /// the first points of @p volume) to @p out.
  void
  write_msh(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface, const MshOptions &options = {});

  /// Writes a MEDIT .mesh file (Triangles with their tag, Tetrahedra with their region).
  void
  write_medit(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface);

  /// Writes to @p path atomically, the format chosen by the extension (.msh, .mesh or .vtu).
  void
  write_volume_mesh(const std::string &path, const VolumeMesh &volume, const SurfaceMesh &surface,
                    const MshOptions &options = {});
} // namespace intact
