/**
 * @file
 * Building a TetMesh from a plain list of tetrahedra.
 */
#pragma once

#include <intact/base/exceptions.h>
#include <intact/mesh/tet_mesh.h>

#include <array>
#include <vector>

namespace intact
{
  /// A tet list that does not describe a manifold tetrahedral mesh.
  class InvalidTetListError : public Error
  {
  public:
    InvalidTetListError(const std::string &what, std::vector<std::size_t> tets);
    /// Indices (in the caller's list) of the tets involved.
    std::vector<std::size_t> tets;
  };

  /**
   * Makes a mesh of @p points and @p tets: orients every tet positively
   * (exact orient3d, swapping two vertices when negative), links shared
   * faces, and closes every boundary face with a ghost tet so that each
   * face has two sides.  Vertex ids are the indices into @p points.
   *
   * This is how hand-built test configurations and meshes coming back from
   * other codes (deal.II, files) enter intact.  The boundary need not be
   * convex: the ghosts then close a non-convex surface, which
   * check_validity() accepts unless asked to check the convex hull.
   *
   * A boundary edge of more than two boundary faces (solids that touch
   * along it) has its ghosts linked across the exterior wedges, in the
   * exact order of the faces round the edge (order_around_edge()).
   *
   * @throws InvalidTetListError naming the tets for a vertex index out of
   * range, a flat tet, a face shared by more than two tets, or a boundary
   * edge whose faces do not alternate between solid and exterior (tets
   * that overlap there).
   */
  TetMesh
  build_from_tets(const std::vector<Point3> &points, const std::vector<std::array<VertexId, 4>> &tets);
} // namespace intact
