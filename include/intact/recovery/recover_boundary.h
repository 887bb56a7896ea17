/**
 * @file
 * The whole of Algorithm 1: a tetrahedral mesh of the volume bounded by
 * closed triangle surfaces in which every input triangle is a face, every
 * boundary face is an input triangle and no Steiner point is left on the
 * boundary.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/volume_mesh.h>
#include <intact/recovery/suppression_order.h>
#include <intact/relocation/relocate_point.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace intact
{
  /// When Step 4 recovers planar patches by re-meshing their cavity
  /// (recover_patch_by_cavity()) instead of Steiner points in their plane.
  enum class PlanarPatches
  {
    /// Never: the paper's route only.
    never,
    /// Only if the paper's route cannot finish: the whole recovery is run
    /// again with patches.  Where both finish, the paper's route meshes
    /// boxes and cubes better (one interior point at the centre, not one
    /// per patch).  With 36 or more edges inside planes missing after the
    /// paper's flips, its route stops there and the planar one runs: it
    /// has never finished so on the corpus (doc/recovery.md).
    when_needed,
    /// Always.
    always,
  };

  /// When Step 3 also removes the edges that block a flip, a few levels
  /// deep, with the flips of a failed try rolled back
  /// (remove_edge_recursively()).
  enum class DeepFlips
  {
    never,
    /// Only if the runs without cannot finish: the recovery is run again
    /// with them (planar route first, then the paper's).  Where the plain
    /// flips finish, they leave fewer flips near the surface, and
    /// suppression finishes faster (doc/recovery.md).
    when_needed,
    always,
  };

  struct RecoveryOptions
  {
    PlanarPatches planar_patches = PlanarPatches::when_needed;
    DeepFlips deep_flips = DeepFlips::when_needed;
    /**
     * Step 3 for edges inside a plane of the surface, in the route with
     * planar patches (see planar_patches): 2D flips of the plane's
     * crossing edges, each made possible by at most one new interior point
     * per side (flip_in_plane()), before any Steiner point goes into the
     * plane.  Off: that route has the paper's flips and the patches only.
     */
    bool plane_flips = true;
    /**
     * Step 3, beyond the paper: an edge that flips leave missing is tried
     * with one Steiner point inside the volume near it, then flips again
     * (recover_edge_by_volume_point()), before Step 4 puts points on it.
     * Such points need no suppression.
     */
    bool volume_points = true;
    /**
     * Step 4, beyond the paper: once the edges are chains, each Steiner
     * point on an edge is removed again where flips allow, while only edges
     * are constraints (remove_segment_point()), and a triangle whose edges
     * are whole again is tried by flips before it gets face points (as
     * TetGen -pY removes its segment points before its facets).  cheese.off
     * is recovered so (doc/recovery.md, session 17).  Off: the paper's
     * Step 4, every point stays until Steps 5-8 suppress it.
     */
    bool segment_point_removal = true;
    /**
     * Step 2, beyond the paper: a flip made while recovering an edge may
     * not make a face that the edge's segment passes through (TetGen's flip
     * eligibility), so that no flip adds to what the segment crosses.  Off:
     * the paper's flips, which may (hammer.obj: 353 edges left by the
     * plain flips instead of 171, doc/recovery.md).
     */
    bool flip_eligibility = true;
    SteinerOrder steiner_order = SteinerOrder::paper;
    std::uint32_t random_seed = 1;
    RelocationOptions relocation;
    unsigned int max_steiner_per_edge = 64;
    unsigned int max_steiner_per_facet = 64;
    /// If Steiner points are left, suppress again from the same mesh with
    /// this many seeded random orders (random_seed + 1, + 2, ...).
    unsigned int suppression_retries = 3;
    /// Mesh the neighbourhood of each of the last locked points again
    /// (remesh_locked_point()).  Local remeshing turns it off: a cavity
    /// that does not recover grows instead, which is cheaper.
    bool remesh_locked_points = true;
    /// Points inside cells that are holes, not regions (as TetGen's hole
    /// points): a hollow sphere, a solid left out of a fluid mesh.
    std::vector<Point3> holes;
    /// Points naming the id of the region they lie in (name_regions());
    /// without them regions are numbered 1, 2, ... (remove_exterior.h).
    std::vector<RegionMarker> regions;
    /// Called at each phase with (phase, done, total); never required.
    std::function<void(const std::string &, std::size_t, std::size_t)> progress;
    /**
     * Called in each run after the Delaunay tetrahedralization of the
     * points (Step 1), before anything uses the triangles beyond the tests
     * of their indices and degeneracy made first; never required.  The
     * Delaunay needs only distinct finite points (prepare_surface()), so a
     * caller may check the triangles (check_surface()) beside it and wait
     * here; an exception thrown here ends the recovery.
     */
    std::function<void()> after_delaunay;
    /**
     * Threads the recovery may use for its final check of the mesh
     * (ValidityOptions::threads): 1 by default, so that a caller inside MPI
     * ranks or a thread pool gets no threads it did not ask for; intact-mesh
     * passes 2.  The result is the same for any number.
     */
    unsigned int threads = 1;
  };

  /// The paper's Table 2 figures for one run, and how it ended.
  struct RecoveryReport
  {
    bool success = false;
    /// What is wrong when it failed: remaining Steiner points with their
    /// positions, triangles that could not be recovered.
    std::vector<std::string> failures;
    std::size_t input_vertices = 0, input_triangles = 0;
    std::size_t missing_edges_after_delaunay = 0, missing_faces_after_delaunay = 0;
    std::size_t missing_edges_after_flips = 0, missing_faces_after_flips = 0;
    /// What is left for Step 4 after the volume points (RecoveryOptions::volume_points).
    std::size_t missing_edges_after_volume_points = 0, missing_faces_after_volume_points = 0;
    std::size_t steiner_points_on_edges = 0, steiner_points_on_faces = 0;
    std::size_t max_steiner_per_edge = 0, max_steiner_per_face = 0;
    std::size_t suppression_iterations = 0, locked_points = 0;
    std::size_t relocations_laplacian = 0, relocations_lp = 0;
    /// Beyond the paper: flips made for locked points, and locked points
    /// removed by collapsing them onto a neighbour.
    std::size_t face_swaps = 0, collapsed_points = 0;
    /// Locked points whose neighbourhood was meshed again (remesh_locked_point()).
    std::size_t remeshed_points = 0;
    /// Input triangles missing after the flips that re-meshing the cavity
    /// of their planar patch recovered, and the interior points it added
    /// (recover_patch_by_cavity()).
    std::size_t faces_recovered_by_cavity = 0, cavity_points = 0;
    /// 1 if the run that produced this report recovered planar patches.
    std::size_t planar_patches = 0;
    /// 1 if that run used deep flips (DeepFlips); the number of runs made.
    std::size_t deep_flips = 0, runs = 0;
    /// Extra points of the equal-weight Cases I and II (§3.2.2).
    std::size_t equal_weight_points = 0;
    /// 1 if the first order finished; more if retries were needed.
    std::size_t suppression_attempts = 0;
    /// How the retries got back the mesh the first attempt began with: by
    /// rolling back the journal of the attempts before, or from a copy of
    /// the mesh, which the journal becomes once it holds more entries than
    /// half the tet slots (a failed attempt that worked on most of the mesh).
    std::size_t retries_from_journal = 0, retries_from_copy = 0;
    std::size_t boundary_steiner_points_remaining = 0;
    std::size_t interior_points = 0, tets = 0, points = 0, regions = 0;
    /// Interior points that flip_in_plane() added to recover edges in planes.
    std::size_t plane_flip_points = 0;
    /// Edges that recover_edge_by_volume_point() recovered, each with one interior point.
    std::size_t volume_points = 0;
    /// Of those, the points collapsed onto a neighbour once the boundary was recovered.
    std::size_t volume_points_removed = 0;
    /// Edge Steiner points removed before the facets (remove_segment_point()),
    /// of steiner_points_on_edges.
    std::size_t segment_points_removed = 0;
    /// Of missing_edges_after_flips (before the volume points), those whose
    /// two triangles are coplanar.
    std::size_t planar_edges_missing_after_flips = 0;
    /// Wall seconds per phase, and "total".
    std::map<std::string, double> seconds;

    /// The report as one JSON object (keys as above).
    std::string
    to_json() const;
  };

  struct BoundaryRecovery
  {
    RecoveryReport report;
    /// Empty unless report.success: a mesh that breaks the boundary is never returned.
    VolumeMesh mesh;
  };

  /**
   * Runs Algorithm 1 on @p surface (closed, possibly several nested or
   * touching shells; orientation not used).  Throws intact::Error for input
   * that is not a surface it can mesh (index out of range, degenerate
   * triangle, duplicate points) and RegionMarkerError for a region point
   * that names no region (after the recovery, which locates it); returns report.success == false, with the
   * reasons, when the recovery itself cannot finish.
   */
  BoundaryRecovery
  recover_boundary(const SurfaceMesh &surface, const RecoveryOptions &options = {});
} // namespace intact
