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
    Assert(!journaling(), dealii::ExcMessage("vertex arrays replaced during a journal"));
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
        save_tet(t);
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
    save_tet(t);
    tet_flags_[t] = deleted;
    records_[t].neighbors[0] = free_head_;
    free_head_ = t;
    ++n_free_;
  }

  void
  TetMesh::begin_journal()
  {
    journal_marks_.push_back(
      {saved_tets_.size(), saved_vertices_.size(), tet_flags_.size(), points_.size(), n_free_, free_head_});
    journal_slots_ = tet_flags_.size();
    journal_vertices_ = points_.size();
  }

  void
  TetMesh::rollback()
  {
    Assert(journaling(), dealii::ExcMessage("no journal to roll back"));
    const JournalMark m = journal_marks_.back();
    // Newest first, so that each slot ends with its oldest saved contents.
    for (std::size_t i = saved_tets_.size(); i-- > m.saved_tets;)
      {
        const SavedTet &s = saved_tets_[i];
        records_[s.t] = s.record;
        // Saved in the middle of an operation, perhaps, but restored between two.
        tet_flags_[s.t] = s.flags & ~(mark_a | mark_b);
      }
    for (std::size_t i = saved_vertices_.size(); i-- > m.saved_vertices;)
      {
        const SavedVertex &s = saved_vertices_[i];
        points_[s.v] = s.point;
        vertex_tet_[s.v] = s.tet;
      }
    records_.resize(m.slots);
    tet_flags_.resize(m.slots);
    points_.resize(m.vertices);
    vertex_tet_.resize(m.vertices);
    n_free_ = m.n_free;
    free_head_ = m.free_head;
    saved_tets_.resize(m.saved_tets);
    saved_vertices_.resize(m.saved_vertices);
    end_journal();
  }

  void
  TetMesh::end_journal()
  {
    Assert(journaling(), dealii::ExcMessage("no journal to end"));
    journal_marks_.pop_back();
    if (journal_marks_.empty())
      {
        saved_tets_.clear();
        saved_vertices_.clear();
        journal_slots_ = journal_vertices_ = 0;
      }
    else
      {
        // An outer journal records, beyond its own mark, what the inner
        // one recorded: the inner entries stay, the bounds go back.
        journal_slots_ = journal_marks_.back().slots;
        journal_vertices_ = journal_marks_.back().vertices;
      }
  }

  void
  TetMesh::release_journal_memory()
  {
    Assert(!journaling(), dealii::ExcMessage("a journal is open"));
    std::vector<SavedTet>().swap(saved_tets_);
    std::vector<SavedVertex>().swap(saved_vertices_);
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
