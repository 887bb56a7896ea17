/**
 * @file
 * Local remeshing around a moving interface (issue 7): the step an FSI
 * time loop calls each time the structure moves.
 *
 * The interface vertices move; the free vertices near them follow by a
 * discrete harmonic extension of the motion; tets that are then inverted
 * or worse than a threshold, with the stars of their free vertices, are
 * grown into cavities, and each cavity is
 * meshed again through the boundary recovery engine (recover_boundary(),
 * the paper's Algorithm 1) with its own boundary and the interface
 * triangles inside it as the input surface.  So the cavity faces and the
 * interface triangles are kept exactly and no Steiner point lands on them.
 * The cavity is then refined and optimised inside only (refine_mesh()) and
 * stitched in.
 *
 * A step is a transaction: either every cavity is remeshed and committed,
 * or nothing changes (the positions go back) and the step reports why.
 * The mesh is never left broken.
 *
 * Cost follows the cavities: the mesh keeps its vertex-to-tet lists, so
 * relaxation, the search for bad tets, growth and stitching touch only the
 * moved vertices' neighbourhood; no step passes over all tets (volume()
 * does, once, when the caller wants the arrays).
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/volume_mesh.h>
#include <intact/refinement/refine_mesh.h>

#include <memory>
#include <string>
#include <vector>

namespace intact
{
  struct RemeshOptions
  {
    /// Tets of the moved neighbourhood with a dihedral angle below this
    /// (degrees), or not strictly positive, are remeshed.
    double dihedral_threshold = 5.0;
    /// Layers of face neighbours added at first around the bad tets and
    /// the stars of their free vertices.
    unsigned int cavity_layers = 1;
    /// How many times a cavity that cannot be remeshed grows by a layer.
    unsigned int max_growth = 6;
    /// Free vertices within this many edges of a moved vertex follow it.
    unsigned int relax_layers = 3;
    /// Jacobi sweeps of the harmonic extension of the motion.
    unsigned int relax_sweeps = 20;
    /// A move that fails is made in 2 halves, each of which may halve
    /// again, up to this many substeps in all (1: never).
    unsigned int max_substeps = 4;
    /// Refine and optimise inside each cavity after recovery (issue 6).
    bool refine = true;
    /// Without refinement.refinement.size, a cavity is refined to the size
    /// of the tets it replaces (1.1 times their mean edge length).
    MeshRefinementOptions refinement;
  };

  enum class RemeshStatus
  {
    /// Every tet the step touched is positive and above the threshold.
    success,
    /// Committed and conforming, but some new tet is below the threshold.
    quality_missed,
    /// Nothing committed: the mesh is as before the step.
    failed,
  };

  struct RemeshReport
  {
    RemeshStatus status = RemeshStatus::success;
    /// Why the step failed, or which tets missed the threshold.
    std::string reason;
    std::size_t moved_vertices = 0, relaxed_vertices = 0;
    /// Tets below the threshold (or inverted) after the motion.
    std::size_t bad_tets = 0;
    std::size_t cavities = 0, cavity_tets = 0, new_tets = 0, new_points = 0;
    /// Constrained faces (interface triangles) inside the cavities, kept as faces.
    std::size_t inner_constraints = 0;
    /// Layers added beyond cavity_layers because a cavity failed first.
    std::size_t growth_steps = 0;
    /// Optimisation rounds that changed the mesh.
    std::size_t optimized_regions = 0;
    /// Substeps the move was made in (more than 1 when it had to be halved).
    std::size_t substeps = 1;
    /// Worst dihedral angle (degrees) over the new tets and the moved
    /// neighbourhood's tets.
    double worst_dihedral = 180;
    double seconds = 0;
    /// Parts of it: motion, relaxation and the search for bad tets; the
    /// cavities (recovery, refinement, growth, stitching); the optimisation.
    double seconds_relax_and_find = 0, seconds_cavities = 0, seconds_optimize = 0;
  };

  /**
   * A tet mesh that can move its boundary vertices and remesh locally.
   * Vertices 0 .. surface.points.size() - 1 are the surface's (fixed
   * unless moved), in both the input and volume(); other vertices are free.
   */
  class MovingMesh
  {
  public:
    /**
     * @p mesh must be a mesh of @p surface's domain with the surface
     * points first (recover_boundary()'s output, refined or not): every
     * triangle of @p surface is a face, constrained from then on.
     * Throws intact::Error if it is not (a triangle that is not a face,
     * a tet that is not positive).
     */
    MovingMesh(const VolumeMesh &mesh, const SurfaceMesh &surface);
    ~MovingMesh();
    MovingMesh(MovingMesh &&) noexcept;
    MovingMesh &
    operator=(MovingMesh &&) noexcept;

    /**
     * Moves surface vertex @p vertices[i] to @p positions[i], relaxes the
     * free vertices near them and remeshes where needed; a move that
     * cannot be remeshed at once is made in halves (options.max_substeps).
     * Throws
     * intact::Error for a vertex that is not a surface vertex or a
     * position that is not finite; every other failure is a
     * RemeshStatus::failed report, with the mesh unchanged.
     */
    RemeshReport
    move(const std::vector<VertexId> &vertices, const std::vector<Point3> &positions,
         const RemeshOptions &options = {});

    /// The mesh as arrays: the surface points first, then the free points
    /// in use (renumbered densely), the live tets in a stable order.
    VolumeMesh
    volume() const;

    /// The surface at its current position.
    const SurfaceMesh &
    surface() const;

    /// Live tets now.
    std::size_t
    n_tets() const;

  private:
    /// One attempt at the whole move (move() halves it when this fails).
    RemeshReport
    move_once(const std::vector<VertexId> &vertices, const std::vector<Point3> &positions,
              const RemeshOptions &options);

    struct State;
    std::unique_ptr<State> state_;
  };
} // namespace intact
