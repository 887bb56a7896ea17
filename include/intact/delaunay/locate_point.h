/**
 * @file
 * Point location by a stochastic visibility walk.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <cstdint>

namespace intact
{
  /// Where locate_point() found a point.
  struct LocateResult
  {
    enum class Kind
    {
      /// In the closed real tet `tet` (interior, on a face or an edge).
      inside,
      /// Outside the convex hull: `tet` is a ghost whose hull face the point
      /// lies strictly beyond.
      outside_hull,
      /// Exactly on vertex `vertex` of `tet`.
      on_vertex,
    };
    Kind kind;
    TetId tet;
    VertexId vertex = invalid_vertex;
    /// Tets visited, for statistics.
    std::uint32_t steps = 0;
  };

  /**
   * Walks from @p start towards @p p: from the current tet it crosses a face
   * whose plane separates the tet from p (exact orient3d), trying the faces
   * in an order that starts at a pseudo-random face.  The randomisation
   * (Devillers, Pion and Teillaud's stochastic walk) guarantees termination
   * also on degenerate and non-Delaunay triangulations; the generator is
   * the caller's @p random_state, so runs are reproducible.
   *
   * After a number of steps far beyond any walk in a valid mesh the walk
   * gives up and scans every tet instead, so a broken mesh cannot hang it.
   *
   * @pre start is a live tet of a mesh whose ghosts close a convex hull.
   * @throws Error, naming the point, when the scan finds no tet either
   * (a mesh that breaks the precondition).
   *
   * @p orient_bound > 0 is the error bound of a static orient3d filter for
   * a box holding every point of the mesh and @p p (see
   * InsertWorkspace::orient_bound); 0 asks the exact predicate every time.
   */
  LocateResult
  locate_point(const TetMesh &mesh, const Point3 &p, TetId start, std::uint32_t &random_state,
               double orient_bound = 0);
} // namespace intact
