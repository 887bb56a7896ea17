/**
 * @file
 * A recovered mesh opened up for the interior work of the paper's Steps 6
 * and 8 (refinement, optimisation): a TetMesh whose input triangles are
 * constrained faces, whose input vertices are fixed, and whose regions are
 * remembered across the boundary so that they can be given back after any
 * number of insertions and flips.
 *
 * Every operation that works on a DomainMesh keeps three promises: it
 * never crosses or removes a constrained face (so the boundary stays
 * exactly the input), never moves a vertex below n_fixed, and never puts a
 * vertex on a constrained face or edge.
 */
#pragma once

#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>
#include <intact/mesh/volume_mesh.h>
#include <intact/recovery/boundary_constraints.h>

#include <unordered_map>
#include <vector>

namespace intact
{
  struct DomainMesh
  {
    /// The domain tets, closed by ghosts over the outer and hole boundaries.
    TetMesh mesh;
    /// Vertices [0, n_fixed) are the input vertices: on the boundary, never moved.
    VertexId n_fixed = 0;
    /// Vertices [n_fixed, n_recovered) are the interior points the boundary
    /// recovery left (suppressed Steiner points, where suppression put
    /// them); later ones were placed by refinement.
    VertexId n_recovered = 0;
    /// The local spacing at each vertex (the size field's samples).
    std::vector<double> vertex_size;
    /**
     * For each input triangle (sorted key), the region on its two sides:
     * [0] on the side where the sorted triangle is seen counter-clockwise
     * (its positive side), [1] on the other; -1 for no domain (outside).
     */
    std::unordered_map<FaceKey, std::array<int, 2>, FaceKeyHash> face_regions;
  };

  /**
   * Builds the DomainMesh of @p volume, a mesh of @p surface's domain
   * (recover_boundary()'s output, or any mesh whose boundary faces are the
   * input triangles, with the input points first).  Vertex sizes: the mean
   * length of the incident input edges at an input vertex, the mean length
   * of the incident mesh edges elsewhere.
   *
   * @throws Error if a boundary face of @p volume is not an input triangle.
   */
  DomainMesh
  make_domain_mesh(const SurfaceMesh &surface, const VolumeMesh &volume);

  /// Side (0 or 1, as in DomainMesh::face_regions) of face @p f of tet @p t, by the parity of its vertex order.
  unsigned int
  face_side(const TetMesh &mesh, TetId t, unsigned int f);

  /**
   * The plain mesh again: the input points first with their indices, the
   * used vertices after them in id order, the real tets in slot order, and
   * each tet's region found by a flood fill across unconstrained faces
   * seeded by face_regions.
   */
  VolumeMesh
  extract_volume_mesh(const DomainMesh &domain);
} // namespace intact
