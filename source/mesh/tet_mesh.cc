#include <intact/base/exceptions.h>
#include <intact/mesh/tet_mesh.h>

#include "base/assert.h"

namespace intact
{
  void
  TetMesh::reserve(const std::size_t n_vertices, const std::size_t n_tets)
  {
    points_.reserve(n_vertices);
    vertex_tet_.reserve(n_vertices);
    records_.reserve(n_tets);
    tet_flags_.reserve(n_tets);
  }

  VertexId
  TetMesh::add_vertex(const Point3 &p)
  {
    if (points_.size() >= invalid_vertex)
      throw Error("more than 2^32 - 2 vertices: beyond 32-bit vertex ids");
    points_.push_back(p);
    vertex_tet_.push_back(invalid_tet);
    return static_cast<VertexId>(points_.size() - 1);
  }

  void
  TetMesh::replace_vertex_arrays(std::vector<Point3> &&points, std::vector<TetId> &&vertex_tet)
  {
    AssertDimension(points.size(), points_.size());
    AssertDimension(vertex_tet.size(), points_.size());
    points_ = std::move(points);
    vertex_tet_ = std::move(vertex_tet);
  }

  void
  TetMesh::grow_tet_arrays()
  {
    // Grow by a quarter rather than libstdc++'s doubling: the tet arrays
    // are the largest allocation of a mesh, and doubling would leave up to
    // half of it unused.
    const std::size_t n = tet_flags_.capacity();
    const std::size_t target = n + n / 4 + 1024;
    if (target >= (std::size_t(1) << 30))
      throw Error("more than 2^30 tetrahedra: beyond 32-bit face references");
    records_.reserve(target);
    tet_flags_.reserve(target);
  }

  TetId
  TetMesh::create_tet(const VertexId a, const VertexId b, const VertexId c, const VertexId d)
  {
    TetId t;
    if (free_head_ != invalid_tet)
      {
        t = free_head_;
        free_head_ = records_[t].neighbors[0];
        --n_free_;
        tet_flags_[t] = 0;
        records_[t] = {{a, b, c, d}, {invalid_face, invalid_face, invalid_face, invalid_face}};
        return t;
      }
    if (tet_flags_.size() == tet_flags_.capacity())
      grow_tet_arrays();
    t = static_cast<TetId>(tet_flags_.size());
    records_.push_back({{a, b, c, d}, {invalid_face, invalid_face, invalid_face, invalid_face}});
    tet_flags_.push_back(0);
    return t;
  }

  void
  TetMesh::delete_tet(const TetId t)
  {
    Assert(!is_deleted(t), dealii::ExcMessage("tet deleted twice"));
    tet_flags_[t] = deleted;
    records_[t].neighbors[0] = free_head_;
    free_head_ = t;
    ++n_free_;
  }

  std::size_t
  TetMesh::n_real_tets() const
  {
    std::size_t n = 0;
    for (TetId t = 0; t < tet_flags_.size(); ++t)
      if (!is_deleted(t) && !is_ghost(t))
        ++n;
    return n;
  }

  std::size_t
  TetMesh::tet_array_bytes() const
  {
    return records_.capacity() * sizeof(TetRecord) + tet_flags_.capacity() * sizeof(std::uint16_t);
  }

  std::size_t
  TetMesh::vertex_array_bytes() const
  {
    return points_.capacity() * sizeof(Point3) + vertex_tet_.capacity() * sizeof(TetId);
  }
} // namespace intact
