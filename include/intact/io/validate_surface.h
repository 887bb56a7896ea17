/**
 * @file
 * What is wrong with an input surface, found before any meshing (issue 5):
 * each problem with its kind, the ids and the coordinates involved.
 * Exactly duplicate vertices are merged (a warning); the mesher itself
 * never sees them.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <string>
#include <vector>

namespace intact
{
  struct SurfaceProblem
  {
    enum class Kind
    {
      index_out_of_range,
      non_finite_vertex,
      degenerate_triangle,
      duplicate_triangle,
      open_edge,
      duplicate_vertex,
      unused_vertex,
      self_intersection,
      non_manifold_vertex,
      near_duplicate_vertex,
      inconsistent_orientation,
      /// The points are collinear or coplanar, or fewer than four distinct.
      degenerate_input,
      /// The file is not a surface of its format (a reader's InputError).
      file_format,
      /// Coordinates outside the range the exact predicates are safe in.
      coordinate_range,
      /// A hole or region point that names no cell, or contradicts another.
      marker,
      /// The boundary could not be recovered (a Steiner point left, ...).
      recovery_failure,
      /// The refinement or optimisation failed.
      refinement_failure,
    };
    Kind kind;
    std::string message;
    /// The input triangles involved (their indices in the surface).
    std::vector<std::size_t> triangles = {};
    /// The vertices involved (indices in the surface as it was checked).
    std::vector<VertexId> vertices = {};
    /// Where: the vertices' coordinates, or the point of contact of two
    /// crossing triangles.
    std::vector<Point3> points = {};
  };

  struct SurfaceValidation
  {
    /// Problems that make the surface unusable (exit code 2 in the tools).
    std::vector<SurfaceProblem> errors;
    /// Problems repaired or harmless: merged duplicates, unused vertices.
    std::vector<SurfaceProblem> warnings;
    /// Counts before the lists were capped.
    std::size_t n_errors = 0, n_warnings = 0;
    bool
    valid() const
    {
      return n_errors == 0;
    }
  };

  /**
   * Checks @p surface, merging exactly duplicate vertices into the one of
   * lowest index: the others leave the point list, later vertices move
   * down and the triangles are renumbered.
   * Errors: indices out of range, non-finite coordinates, degenerate
   * triangles (a repeated corner, or collinear corners under exact
   * predicates), triangles given twice, open edges (an edge of one
   * triangle only: the boundary is not closed), triangles that cross
   * each other (find_self_intersections()), and non-manifold vertices
   * (separate fans of triangles meeting at one vertex).  Edges of three or
   * more triangles are accepted: they are where interfaces between regions
   * meet.  Warnings: merged duplicates, unused vertices, vertices closer
   * than near_duplicate_tolerance of the model's size, and inconsistent
   * orientation (ignored: the mesher does not need it).  At most
   * @p max_reported problems of each list are kept.  Without
   * @p self_intersections the crossing test, the one costly check, is
   * left to find_crossing_triangles(), which a caller may run beside the
   * meshing (intact-mesh does, on its second core).
   */
  /// The largest coordinate magnitude taken (prepare_surface() refuses others).
  inline constexpr double max_coordinate = 1e50;
  /// The smallest model taken, by the largest side of its bounding box.
  inline constexpr double min_model_size = 1e-50;

  /// Distinct vertices closer than this fraction of the bounding-box diagonal get a warning.
  inline constexpr double near_duplicate_tolerance = 1e-10;

  SurfaceValidation
  validate_surface(SurfaceMesh &surface, std::size_t max_reported = 20, bool self_intersections = true);

  /**
   * The first part of validate_surface(), the only one that changes
   * @p surface: non-finite coordinates and indices out of range (errors,
   * after which nothing else can be checked), coordinates beyond
   * max_coordinate or a model smaller than min_model_size (errors), then the merging of exactly
   * duplicate vertices (warnings).  A surface that passes holds distinct
   * finite points, all a Delaunay tetrahedralization needs, so that
   * check_surface() may run beside it (intact-mesh does).
   */
  SurfaceValidation
  prepare_surface(SurfaceMesh &surface, std::size_t max_reported = 20);

  /**
   * The rest of validate_surface(), for a surface that prepare_surface()
   * passed: degenerate and repeated triangles, open edges, crossings (with
   * @p self_intersections), non-manifold vertices, and the warnings about
   * near duplicates, orientation and unused vertices.  Reads @p surface only.
   */
  SurfaceValidation
  check_surface(const SurfaceMesh &surface, std::size_t max_reported = 20, bool self_intersections = true);

  /// Appends the problems of @p more to @p v, keeping each list capped at @p max_reported.
  void
  append_problems(SurfaceValidation &v, const SurfaceValidation &more, std::size_t max_reported = 20);

  /**
   * The self-intersection errors of validate_surface() alone, for a
   * surface that passed the other checks (indices in range, no duplicate
   * vertices).  Reads @p surface only, so it may run while another thread
   * meshes it.
   */
  SurfaceValidation
  find_crossing_triangles(const SurfaceMesh &surface, std::size_t max_reported = 20);
} // namespace intact
