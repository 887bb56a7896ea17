/**
 * @file
 * The one call that meshes a surface as intact-mesh does: the input is
 * validated (every problem reported, with the ids and coordinates
 * involved), the boundary recovered (the paper's Algorithm 1), the volume
 * optionally refined and optimised, and everything measured in a report.
 * It is what the command-line tool, the Python package and a solver's own
 * code call; recover_boundary() stays available to experts.
 *
 * @code
 * intact::SurfaceMesh surface = intact::read_surface("part.msh");
 * intact::MeshOptions options;
 * options.refine = true;
 * const intact::MeshResult r = intact::mesh_surface(surface, options);
 * if (r.status != intact::MeshStatus::success)
 *   for (const intact::SurfaceProblem &p : r.problems) ... p.message, p.triangles, p.points
 * else
 *   intact::write_volume_mesh("part_volume.msh", r.mesh, r.surface);
 * @endcode
 */
#pragma once

#include <intact/geometry/mesh_quality.h>
#include <intact/io/validate_surface.h>
#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/volume_mesh.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include <functional>
#include <string>
#include <vector>

namespace intact
{
  /// The version of the library, "MAJOR.MINOR.PATCH".
  const char *
  version();

  /// How a mesh_surface() call ended.
  enum class MeshStatus
  {
    /// A valid mesh: every input triangle a face, no boundary Steiner point.
    success,
    /// The input is not a closed, non-self-intersecting surface the mesher
    /// takes (MeshResult::problems says what and where); nothing was meshed.
    invalid_input,
    /// The input is valid but the boundary could not be recovered (or the
    /// refinement failed); no mesh is returned, the problems say why.
    recovery_failed,
  };

  /// "success", "invalid_input" or "recovery_failed".
  const char *
  to_string(MeshStatus status);

  struct MeshOptions
  {
    /// The recovery's options (routes, orders, seed, holes, regions).  Its
    /// threads and progress fields are set by mesh_surface() from the ones below.
    RecoveryOptions recovery;
    /// Add interior points (Delaunay refinement) and optimise.
    bool refine = false;
    MeshRefinementOptions refinement;
    /// Threads: 1 (the default) starts none.  With 2 the checks of the
    /// input's triangles run beside the Delaunay, and the recovery's final
    /// check on a second thread; the result is the same for any number.
    unsigned int threads = 1;
    /**
     * With refine: the most points the refinement may be asked for.  A
     * size that asks for more (an estimate from the domain's volume,
     * 1.5 V / size^3) is refused before any point is inserted, with the
     * estimate and its memory in the problem: a mistyped --size must not
     * fill the machine's memory.  0 allows any number.
     */
    std::size_t max_points = 20'000'000;
    /// Measure the quality of the result into MeshReport::quality.
    bool measure_quality = true;
    /// At most this many problems of each list (errors, warnings) are kept.
    std::size_t max_reported = 20;
    /// Called with the phase's name and the fraction of it done, from the
    /// calling thread.  It may throw to cancel the run; the exception then
    /// leaves mesh_surface().
    std::function<void(const std::string &phase, double fraction)> progress;
  };

  /// What a run did and measured.
  struct MeshReport
  {
    /// The paper's Table 2 figures and the phase times (seconds, by phase).
    RecoveryReport recovery;
    bool refined = false;
    MeshRefinementReport refinement;
    /// Of the result, when MeshOptions::measure_quality and a mesh was made.
    QualityStatistics quality;
    bool quality_measured = false;
    /// With refinement: the tets whose smallest dihedral angle is below the
    /// refinement's target (RefinementOptions::sliver_bound), which is
    /// reached when this is 0.
    std::size_t tets_below_dihedral_target = 0;
    /// The options the run used, as JSON (an object).
    std::string options_json;

    /// The whole report as a JSON object: the version, the status, the
    /// options, the recovery's figures, the refinement's and the quality.
    std::string
    to_json(MeshStatus status) const;
  };

  struct MeshResult
  {
    MeshStatus status = MeshStatus::invalid_input;
    /// What made the run fail: input problems, or the recovery's reasons.
    std::vector<SurfaceProblem> problems;
    /// What was repaired or is harmless (merged duplicates, unused vertices).
    std::vector<SurfaceProblem> warnings;
    /// The counts before the lists were capped at MeshOptions::max_reported.
    std::size_t n_problems = 0, n_warnings = 0;
    /// The surface as meshed: the input with exact duplicate vertices
    /// merged and the vertices on no triangle that lie outside it dropped
    /// (a warning each).  The mesh's first points are its points, and the
    /// writers take it with the mesh.
    SurfaceMesh surface;
    /// On success only: points (the surface's first), positive tets, a region per tet.
    VolumeMesh mesh;
    MeshReport report;
  };

  /**
   * Meshes the volume bounded by @p surface.  The surface's own holes and
   * region points (from .poly and .smesh files) are added to the options'.
   *
   * Never throws for bad input or a failed recovery: those come back as
   * MeshStatus::invalid_input or recovery_failed with their problems.  It
   * throws only what it cannot report (std::bad_alloc) and what the
   * progress callback throws.  Deterministic: the same surface and options
   * give the same mesh, for any number of threads.
   */
  MeshResult
  mesh_surface(const SurfaceMesh &surface, const MeshOptions &options = {});
} // namespace intact
