/**
 * @file
 * Bowyer–Watson insertion of one vertex (the paper's Algorithm 1, step 2).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <cstdint>
#include <vector>

namespace intact
{
  /**
   * Scratch memory of insert_point(), reused from one insertion to the next
   * so that inserting a million points makes no allocation after the first
   * few.  One workspace per thread.
   */
  class InsertWorkspace
  {
  public:
    /// Seed of the walk's face choice; fixed, so runs are reproducible.
    std::uint32_t random_state = 2463534242u;

    /**
     * Keep every vertex's incident tet up to date (four writes per new
     * tet).  A batch build turns this off and recomputes them in one pass
     * at the end (renumber_vertices()); any other caller keeps it on.
     */
    bool maintain_vertex_tets = true;

    /**
     * Constrained insertion (the paper's §3 "enhanced Delaunay insertion"):
     * the cavity never crosses a constrained face and never swallows a
     * constrained edge, and it is shrunk until the new vertex sees every
     * face of its boundary, so the result is valid but not Delaunay across
     * constraints.
     */
    bool respect_constraints = false;
    /**
     * When every point of the mesh lies in a box known in advance: the
     * error bound of a static insphere filter for that box (see
     * geometry/exact_predicates.h), so that most insphere tests are one
     * determinant and a comparison; the exact predicate decides the rest.
     * 0, the default, always asks the exact predicate (whose own filter is
     * semi-static).  delaunay_tetrahedralize() sets it for its input.
     */
    double insphere_bound = 0;
    /// The same for the orient3d tests of the walk (exact::orient_box_bound()).
    double orient_bound = 0;
    /// The box the two bounds hold for: insert_point() turns both off for
    /// good before it inserts a point outside it.
    std::array<Point3, 2> filter_box{};

    /**
     * A face of the cavity boundary, recorded as the new tet it will carry:
     * the cavity tet's vertices with the new vertex at position `face`,
     * and the outside face glued to it.  Recorded during the search, while
     * the cavity tet is in cache.
     */
    struct BoundaryFace
    {
      std::array<VertexId, 4> vertices;
      FaceRef outside;
      unsigned int face;
      /// Constraint marks the new tet inherits: the face's, and its edges'.
      std::uint16_t flags;
    };
    std::vector<TetId> cavity;
    std::vector<BoundaryFace> boundary;
    std::vector<TetId> tested_outside;
    std::vector<TetId> new_tets;

    /**
     * Linking the new tets: each boundary vertex of the cavity gets a small
     * local number, and half-edge (a, b) of the cavity boundary is a cell
     * of a dense table indexed by the two local numbers.  Every half-edge's
     * twin is written in the same insertion, so stale cells are never read
     * and the table needs no clearing.
     */
    static constexpr unsigned int max_local_vertices = 64;
    std::vector<std::uint16_t> local_index;              // per mesh vertex; 0 = none
    std::vector<VertexId> local_vertices;                // to reset local_index
    /// Per new tet: the cells of its three half-edges, then of their twins.
    std::vector<std::array<std::uint16_t, 6>> half_edge_cells;
    std::vector<FaceRef> half_edges;             // max_local_vertices^2

    /// Fallback for larger cavities (cospherical input): an open-addressing
    /// table of boundary edges, cleared by stamps.
    struct EdgeSlot
    {
      std::uint64_t key;
      FaceRef face;
      std::uint32_t stamp;
    };
    std::vector<EdgeSlot> edge_table;
    std::uint32_t stamp = 0;

    /// The constrained insertion's test of a swallowed vertex: per mesh
    /// vertex, the shrink round in which it was last seen on the cavity's
    /// boundary (a lookup where a sorted list cost a sort and a search).
    std::vector<std::uint32_t> on_boundary_round;
    std::uint32_t boundary_round = 0;
  };

  /// What insert_point() did.
  struct InsertResult
  {
    enum class Status
    {
      inserted,
      /// The point coincides with an existing vertex; nothing changed.
      duplicate,
      /// With respect_constraints: no cavity around the point keeps every
      /// constraint and is star-shaped (the point lies on a constrained
      /// face, for instance); nothing changed.
      rejected,
    };
    Status status;
    /// For a duplicate: the vertex with the same coordinates.
    VertexId existing_vertex = invalid_vertex;
    /// A real tet incident to the new vertex: a good start for the next walk.
    TetId new_tet = invalid_tet;
    /// Tets removed (cavity) and created.
    std::uint32_t n_removed = 0;
    std::uint32_t n_created = 0;
    /// Tets visited by the point location walk.
    std::uint32_t n_walk_steps = 0;
  };

  /**
   * Inserts vertex @p v (already added to @p mesh) into the Delaunay
   * tetrahedralization by Bowyer–Watson: locate it by a walk from @p hint,
   * grow the cavity of tets whose circumsphere contains it
   * (insphere_perturbed(); for a ghost, the half-space beyond its hull
   * face, or, for a point in the plane of that face, the sphere of the real
   * tet behind it), and fill the cavity with the star of v.  Freed slots
   * are reused.
   *
   * The cavity of a point in a Delaunay tetrahedralization is star-shaped
   * from it, and the symbolic perturbation makes it so also for cospherical
   * and coplanar input, so every new real tet is strictly positive.
   *
   * @pre The mesh is a Delaunay tetrahedralization closed by ghosts
   * (check_validity() with delaunay and convex_hull), or, with
   * InsertWorkspace::respect_constraints, a valid mesh that is Delaunay
   * except across constrained faces.  Constraint marks on the cavity's
   * boundary faces and edges are carried over to the new tets.
   */
  InsertResult
  insert_point(TetMesh &mesh, VertexId v, TetId hint, InsertWorkspace &workspace);
} // namespace intact
