/**
 * @file
 * Index types, named sentinels and the point type shared by every module.
 *
 * Indices are 32-bit: a tetrahedral mesh of a billion cells is far beyond
 * what one process meshes, and halving the index width halves the memory
 * of the connectivity arrays (see mesh/tet_mesh.h).
 */
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace intact
{
  /// A point of R^3 as raw doubles; exact predicates read these directly.
  using Point3 = std::array<double, 3>;

  /// Index of a vertex in a TetMesh (also the index of the input point).
  using VertexId = std::uint32_t;

  /// Index of a tetrahedron slot in a TetMesh.
  using TetId = std::uint32_t;

  /**
   * A face of a tetrahedron encoded as `4 * t + f`: face `f` of tet `t`,
   * opposite its vertex `f`.  One number names both a neighbour and which of
   * its faces is shared (HXT's encoding).
   */
  using FaceRef = std::uint32_t;

  /// The vertex at infinity that closes the convex hull (ghost tets).
  inline constexpr VertexId infinite_vertex = std::numeric_limits<VertexId>::max();
  /// No vertex (an unset slot).
  inline constexpr VertexId invalid_vertex = infinite_vertex - 1;
  /// No tetrahedron (e.g. the incident tet of an unused vertex).
  inline constexpr TetId invalid_tet = std::numeric_limits<TetId>::max();
  /// No face.
  inline constexpr FaceRef invalid_face = std::numeric_limits<FaceRef>::max();

  /// The face reference of face @p f of tet @p t.
  constexpr FaceRef
  make_face(const TetId t, const unsigned int f)
  {
    return 4 * t + f;
  }

  /// The tet of a face reference.
  constexpr TetId
  tet_of(const FaceRef r)
  {
    return r >> 2;
  }

  /// The local face index (0..3) of a face reference.
  constexpr unsigned int
  face_of(const FaceRef r)
  {
    return r & 3u;
  }
} // namespace intact
