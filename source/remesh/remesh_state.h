// The mutable mesh behind MovingMesh, and the steps of a remeshing move
// (one operation per file in this folder).  Private to the library.
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/remesh/moving_mesh.h>

#include <array>
#include <string>
#include <unordered_set>
#include <vector>

namespace intact::remesh
{
  /**
   * Tets as vertex quadruples in slots (dead slots reused), with each
   * vertex's live tets, so that every query is local.  Tets keep the
   * vertex order they were made with: once positive, a quadruple's order
   * is the combinatorial orientation, which still says which side of a
   * face is which when motion has made the tet geometrically inverted.
   */
  struct RemeshState
  {
    SurfaceMesh surface;
    std::size_t n_surface = 0;
    std::vector<Point3> points;
    std::vector<std::array<VertexId, 4>> tets;
    std::vector<int> regions;
    std::vector<char> alive;
    std::vector<std::vector<TetId>> vertex_tets;
    std::vector<TetId> free_tets;
    std::vector<VertexId> free_vertices;
    std::unordered_set<FaceKey, FaceKeyHash> constrained;
    std::size_t n_live = 0;
    /// Tets the last step left below the threshold (their slots may have
    /// been reused since: the next step checks them again).
    std::vector<TetId> pending_bad;

    /// The tet across face @p f (opposite vertex f) of @p t, or invalid_tet.
    TetId
    neighbour(TetId t, unsigned int f) const;
    /// Face @p f of @p t oriented so that t lies on its positive side.
    std::array<VertexId, 3>
    oriented_face(TetId t, unsigned int f) const;
    TetId
    add_tet(const std::array<VertexId, 4> &v, int region);
    void
    remove_tet(TetId t);
    VertexId
    add_point(const Point3 &p);
  };

  /// How far the free vertices within options.relax_layers edges of
  /// @p moved follow them (a harmonic extension of @p displacement, how far
  /// each moved vertex goes); @p state is not changed.
  std::vector<std::pair<VertexId, Point3>>
  relax_vertices(const RemeshState &state, const std::vector<VertexId> &moved, const std::vector<Point3> &displacement,
                 const RemeshOptions &options);

  /// The live tets of the vertices @p touched, each once, in id order.
  std::vector<TetId>
  tets_of(const RemeshState &state, const std::vector<VertexId> &touched);

  /// Of @p candidates, those not strictly positive or with a dihedral
  /// angle below @p threshold degrees.
  std::vector<TetId>
  bad_tets(const RemeshState &state, const std::vector<TetId> &candidates, double threshold);

  /**
   * @p bad and every tet of a free vertex of a tet in @p bad (sorted): the
   * free vertices of bad tets are then inside the cavity, where the
   * remeshing replaces them, instead of fixed on its boundary, where no
   * new tet could move them.
   */
  std::vector<TetId>
  free_vertex_stars(const RemeshState &state, const std::vector<TetId> &bad);

  /// Adds @p layers layers of face neighbours to @p cavity (kept sorted).
  void
  grow_cavity(const RemeshState &state, std::vector<TetId> &cavity, unsigned int layers);

  /**
   * Adds to @p cavity the star of each vertex where its boundary is not a
   * manifold (an edge of more than two boundary faces, a vertex of two
   * fans): recover_boundary() meshes manifold shells.  At most @p rounds
   * rounds; false if the boundary is still pinched.
   */
  bool
  close_cavity(const RemeshState &state, std::vector<TetId> &cavity, unsigned int rounds);

  /// The face-connected parts of @p cavity, each sorted, in order of their first tet.
  std::vector<std::vector<TetId>>
  cavity_components(const RemeshState &state, const std::vector<TetId> &cavity);

  /// A cavity meshed again, not yet stitched in.
  struct CavityMesh
  {
    bool ok = false;
    std::string failure;
    /// Local vertex i < global.size() is mesh vertex global[i]; the
    /// others are new_points[i - global.size()].
    std::vector<VertexId> global;
    std::vector<Point3> new_points;
    std::vector<std::array<VertexId, 4>> tets;
    std::vector<int> regions;
    double worst_dihedral = 180;
    /// Constrained faces (interface triangles) inside the cavity, kept.
    std::size_t inner_constraints = 0;
    /// On failure: tets outside the cavity that must join it (those behind
    /// boundary faces the moved surface crosses).
    std::vector<TetId> grow;
  };

  /// Meshes the polyhedron of the tets @p cavity again (recover_boundary(),
  /// then refine_mesh() if asked) with its boundary and the constrained
  /// faces inside it kept; does not change @p state.
  CavityMesh
  remesh_cavity(const RemeshState &state, const std::vector<TetId> &cavity, const RemeshOptions &options);

  /// Replaces the tets @p cavity by @p mesh; frees the vertices that were
  /// inside only.  Returns the new tets.
  std::vector<TetId>
  stitch_cavity(RemeshState &state, const std::vector<TetId> &cavity, const CavityMesh &mesh);

  /**
   * optimize_mesh() on @p region grown by two layers, with its boundary and
   * its constrained faces fixed and every free vertex inside movable;
   * stitched in only if its worst dihedral angle rises.  Returns the new
   * tets (empty if nothing changed).
   */
  std::vector<TetId>
  optimize_region(RemeshState &state, std::vector<TetId> region, const RemeshOptions &options);
} // namespace intact::remesh
