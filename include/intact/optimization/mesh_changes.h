/**
 * @file
 * Which vertices an optimisation step touched: the worklist that lets a
 * later round of optimize_mesh() skip what it tried before and what has
 * not changed since (the paper's Step 8 repeated, without repeating the
 * work whose outcome is known).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <array>
#include <vector>

namespace intact
{
  /**
   * A copy of the tets' vertices and of the points, taken before a step,
   * and the vertices whose neighbourhood differs after it.
   *
   * A quality flip, a smoothing move or a collapse decided for a tet or a
   * vertex depends only on the tets that contain its vertices and on their
   * points.  So a vertex none of whose tets changed, and none of whose
   * neighbours moved, gets the same answer it got last time: if that was
   * "no", asking again is wasted (on hammer.obj the later rounds were half
   * of the optimisation time).
   */
  class MeshChanges
  {
  public:
    /// Remembers the tets and points of @p mesh as they are now.
    void
    snapshot(const TetMesh &mesh);

    /**
     * Sets @p touched[v] = 1 (resizing it to the mesh's vertex count) for
     * every vertex of a tet slot whose vertices differ from the snapshot
     * (old and new vertices both), and for every vertex of a tet that has
     * a point that moved or is new.  Entries already set stay set.  With
     * @p changed_slots, also appends those slots, in order.
     */
    void
    mark_touched(const TetMesh &mesh, std::vector<char> &touched, std::vector<TetId> *changed_slots = nullptr) const;

  private:
    std::vector<std::array<VertexId, 4>> tets_;
    std::vector<Point3> points_;
  };

  /// Is @p touched set for a vertex of tet @p t?  Vertices past its end
  /// (made after it was filled) count as touched.
  inline bool
  has_touched_vertex(const TetMesh &mesh, const TetId t, const std::vector<char> &touched)
  {
    const VertexId *v = mesh.vertices(t);
    for (unsigned int i = 0; i < 4; ++i)
      if (v[i] != infinite_vertex && (v[i] >= touched.size() || touched[v[i]]))
        return true;
    return false;
  }
} // namespace intact
