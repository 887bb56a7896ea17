/**
 * @file
 * The tetrahedral mesh kernel: compact parallel arrays, HXT's neighbour
 * encoding, ghost tets at an infinite vertex.
 *
 * @code
 *   Anatomy of a tetrahedron (t).  Vertex i is opposite face i.
 *
 *                 v3
 *                 /|\            Positive orientation (every real tet):
 *                / | \             det(v1 - v0, v2 - v0, v3 - v0) > 0,
 *               /  |  \            i.e. v3 sees v0 v1 v2 turn clockwise.
 *              /   |   \
 *             /    |    \        Faces, listed so that the opposite vertex
 *            /     |     \       lies on their positive side:
 *         v0 ------|------ v2      face 0 = (v1, v3, v2)
 *            \     |     /         face 1 = (v0, v2, v3)
 *              \   |   /           face 2 = (v0, v3, v1)
 *                \ | /             face 3 = (v0, v1, v2)
 *                 v1             so orient3d(face f, x) is the orientation
 *                                of t with vertex f replaced by x.
 *
 *   Edges: e0 = (v0,v1)  e1 = (v0,v2)  e2 = (v0,v3)
 *          e3 = (v1,v2)  e4 = (v1,v3)  e5 = (v2,v3)
 *
 *   neighbor(t, f) = 4 * t' + f': tet t' shares face f of t as its face f'.
 * @endcode
 *
 * Storage per tetrahedron slot: 4 vertex ids (16 bytes) and 4 face
 * references (16 bytes) interleaved in one 32-byte record, plus a 16-bit
 * flag word in a parallel array: 34 bytes.  The vertices and neighbours of
 * a tet are interleaved because every hot loop (walk, cavity search, flips)
 * reads both for the same tet: one cache line instead of two.  The flags
 * stay apart so that the scratch marks of a cavity search hit a dense array
 * (32 tets per cache line).  Rare data (tags, sizes) belongs in side tables
 * indexed by TetId.
 *
 * The convex hull is closed by ghost tets: each hull face is shared with a
 * tet whose fourth vertex is intact::infinite_vertex, so every face has two
 * sides and walks need no boundary special case.  A ghost is oriented so
 * that replacing its infinite vertex by a point beyond the hull face gives
 * a positive tet.
 *
 * Deleted slots stay in the arrays with the `deleted` flag and are chained
 * in a free list (through their first neighbour entry) for reuse: erasing
 * from the middle of the arrays would renumber every tet.
 */
#pragma once

#include <intact/base/large_array_allocator.h>
#include <intact/base/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace intact
{
  /// Local numbering tables of the anatomy drawing above.
  namespace tet_numbering
  {
    /// The vertices of face f, ordered so that vertex f is on their positive side.
    inline constexpr unsigned int face_vertex[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
    /// The two vertices of edge e.
    inline constexpr unsigned int edge_vertex[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  } // namespace tet_numbering

  /**
   * A tetrahedral mesh of a point set, closed by ghost tets.
   *
   * Vertices are the points themselves (index = VertexId) plus the implicit
   * infinite vertex; a vertex that no tet uses (for instance a merged
   * duplicate) has vertex_tet() == invalid_tet.
   *
   * The arrays are exposed read-only through raw pointers for the hot loops
   * of the Delaunay and recovery modules; all mutation goes through the
   * member functions so that the free list and counters stay consistent.
   */
  class TetMesh
  {
  public:
    /// Bits of the per-tet flag word.
    enum Flag : std::uint16_t
    {
      /// Bits 0-3: face f is a constraint (an input triangle), one bit per face.
      constrained_face_0 = 1u << 0,
      /// Bits 4-9: edge e is a constraint edge, one bit per local edge.
      constrained_edge_0 = 1u << 4,
      /// All six edge bits.
      constrained_edges = 0x3Fu << 4,
      /// The slot is on the free list.
      deleted = 1u << 10,
      /// Scratch marks for local algorithms; always clear between operations.
      mark_a = 1u << 11,
      mark_b = 1u << 12,
    };

    TetMesh() = default;

    /// Reserves room for @p n_vertices points and @p n_tets tet slots.
    void
    reserve(std::size_t n_vertices, std::size_t n_tets);

    /// @name Vertices
    /// @{

    /// Appends a point; it is used by no tet until a tet names it.
    VertexId
    add_vertex(const Point3 &p);

    std::size_t
    n_vertices() const
    {
      return points_.size();
    }

    const Point3 &
    point(const VertexId v) const
    {
      return points_[v];
    }

    /**
     * Moves vertex @p v to @p p.
     * @warning Moving a used vertex may invert its tets: callers check the
     * star first (the relocation module does).
     */
    void
    set_point(const VertexId v, const Point3 &p)
    {
      save_vertex(v);
      points_[v] = p;
    }

    const std::vector<Point3> &
    points() const
    {
      return points_;
    }

    /// One tet incident to @p v, or invalid_tet for an unused vertex.
    TetId
    vertex_tet(const VertexId v) const
    {
      return vertex_tet_[v];
    }

    void
    set_vertex_tet(const VertexId v, const TetId t)
    {
      save_vertex(v);
      vertex_tet_[v] = t;
    }

    /**
     * Swaps in new per-vertex arrays of the same size (see
     * renumber_vertices()); the tets must already name the new ids.
     */
    void
    replace_vertex_arrays(std::vector<Point3> &&points, std::vector<TetId> &&vertex_tet);
    /// @}

    /// @name Tetrahedra
    /// @{

    /**
     * Takes a slot (from the free list, else appended) and sets its
     * vertices; its neighbours are unset (invalid_face) and its flags clear.
     * @warning Appending may reallocate the arrays: raw pointers obtained
     * before are invalidated.
     */
    TetId
    create_tet(VertexId a, VertexId b, VertexId c, VertexId d);

    /// Puts the slot on the free list.  Its neighbours' links are not touched.
    void
    delete_tet(TetId t);

    /// Number of slots, live or deleted: tet ids run from 0 to this.
    std::size_t
    n_tet_slots() const
    {
      return tet_flags_.size();
    }

    /// Number of live tets (real and ghost).
    std::size_t
    n_live_tets() const
    {
      return tet_flags_.size() - n_free_;
    }

    /// Number of live tets without the infinite vertex (a linear pass).
    std::size_t
    n_real_tets() const;

    bool
    is_deleted(const TetId t) const
    {
      return (tet_flags_[t] & deleted) != 0;
    }

    bool
    is_ghost(const TetId t) const
    {
      const VertexId *v = records_[t].vertices;
      return (v[0] == infinite_vertex) | (v[1] == infinite_vertex) | (v[2] == infinite_vertex) |
             (v[3] == infinite_vertex);
    }

    VertexId
    vertex(const TetId t, const unsigned int i) const
    {
      return records_[t].vertices[i];
    }

    /// The four vertex ids of @p t, for hot loops: valid until the next create_tet().
    const VertexId *
    vertices(const TetId t) const
    {
      return records_[t].vertices;
    }

    /// The four vertex ids of @p t.
    std::array<VertexId, 4>
    tet(const TetId t) const
    {
      const VertexId *v = records_[t].vertices;
      return {v[0], v[1], v[2], v[3]};
    }

    /// The local index (0..3) of vertex @p v in tet @p t, or 4 if absent.
    unsigned int
    local_index(const TetId t, const VertexId v) const
    {
      const VertexId *w = records_[t].vertices;
      return w[0] == v ? 0 : w[1] == v ? 1 : w[2] == v ? 2 : w[3] == v ? 3 : 4;
    }

    bool
    has_vertex(const TetId t, const VertexId v) const
    {
      return local_index(t, v) != 4;
    }

    void
    set_vertex(const TetId t, const unsigned int i, const VertexId v)
    {
      save_tet(t);
      records_[t].vertices[i] = v;
    }

    /// Sets all four vertices of @p t.
    void
    set_vertices(const TetId t, const std::array<VertexId, 4> &v)
    {
      save_tet(t);
      for (unsigned int i = 0; i < 4; ++i)
        records_[t].vertices[i] = v[i];
    }

    /// The four face references of @p t, for hot loops: valid until the next create_tet().
    const FaceRef *
    neighbors(const TetId t) const
    {
      return records_[t].neighbors;
    }

    /// Asks the processor to fetch the record (vertices and neighbours)
    /// and the flags of @p t ahead of their use; a hint only.
    void
    prefetch(const TetId t) const
    {
      __builtin_prefetch(&records_[t]);
      __builtin_prefetch(&tet_flags_[t]);
    }

    FaceRef
    neighbor(const TetId t, const unsigned int f) const
    {
      return records_[t].neighbors[f];
    }

    /// The face across @p r, i.e. the same triangle seen from the other tet.
    FaceRef
    opposite(const FaceRef r) const
    {
      return records_[tet_of(r)].neighbors[face_of(r)];
    }

    /// Sets one side only: face @p a now looks across at @p b.  The caller
    /// sets the other side too (or the mesh is left invalid).
    void
    set_neighbor(const FaceRef a, const FaceRef b)
    {
      save_tet(tet_of(a));
      records_[tet_of(a)].neighbors[face_of(a)] = b;
    }

    /// Makes @p a and @p b the two sides of one face.
    void
    link(const FaceRef a, const FaceRef b)
    {
      save_tet(tet_of(a));
      save_tet(tet_of(b));
      records_[tet_of(a)].neighbors[face_of(a)] = b;
      records_[tet_of(b)].neighbors[face_of(b)] = a;
    }

    std::uint16_t
    flags(const TetId t) const
    {
      return tet_flags_[t];
    }

    void
    set_flags(const TetId t, const std::uint16_t f)
    {
      // The scratch marks are clear between operations: no need to journal them.
      if ((tet_flags_[t] ^ f) & ~(mark_a | mark_b))
        save_tet(t);
      tet_flags_[t] = f;
    }
    /// @}

    /**
     * @name Journal
     * Between begin_journal() and end_journal() every change is recorded,
     * so that rollback() can restore the mesh exactly as it was: vertex and
     * tet ids, neighbours, flags and the free list.  A search through flips
     * (remove_edge_recursively()) tries a sequence and takes it back if it
     * fails.  Journals nest: each rollback() or end_journal() closes the
     * innermost one.
     */
    /// @{
    void
    begin_journal();

    /// Undoes every change since the innermost begin_journal() and closes it.
    void
    rollback();

    /// Keeps the changes and closes the innermost journal.
    void
    end_journal();

    bool
    journaling() const
    {
      return !journal_marks_.empty();
    }

    /// Open journals (nested ones count one each).
    std::size_t
    journal_depth() const
    {
      return journal_marks_.size();
    }

    /// Saved tets and vertices: what the open journals hold.
    std::size_t
    journal_entries() const
    {
      return saved_tets_.size() + saved_vertices_.size();
    }

    /// Gives back the journal's memory; only with no journal open.
    void
    release_journal_memory();
    /// @}

    /**
     * Bytes held by the per-tet arrays (vertices, neighbours, flags), by
     * capacity: what the process really holds, not what is in use.
     */
    std::size_t
    tet_array_bytes() const;

    /// Bytes held by the per-vertex arrays (points and incident tets).
    std::size_t
    vertex_array_bytes() const;

  private:
    void
    grow_tet_arrays();

    std::vector<Point3> points_;
    std::vector<TetId> vertex_tet_;

    /// Vertices and neighbours of one tet, in one half cache line.
    struct alignas(32) TetRecord
    {
      VertexId vertices[4];
      FaceRef neighbors[4];
    };
    static_assert(sizeof(TetRecord) == 32);

    /// The largest arrays of a mesh, read in the geometry's order: on huge pages.
    std::vector<TetRecord, LargeArrayAllocator<TetRecord>> records_;
    std::vector<std::uint16_t, LargeArrayAllocator<std::uint16_t>> tet_flags_;

    TetId free_head_ = invalid_tet;
    std::size_t n_free_ = 0;

    /// The journal: old contents of slots and vertices that existed when it began.
    struct SavedTet
    {
      TetId t;
      TetRecord record;
      std::uint16_t flags;
    };
    struct SavedVertex
    {
      VertexId v;
      Point3 point;
      TetId tet;
    };
    /// Where one journal began.
    struct JournalMark
    {
      std::size_t saved_tets, saved_vertices, slots, vertices, n_free;
      TetId free_head;
    };
    std::vector<JournalMark> journal_marks_;
    std::vector<SavedTet> saved_tets_;
    std::vector<SavedVertex> saved_vertices_;
    /// Slots and vertices at the innermost mark: those beyond it vanish on rollback.
    std::size_t journal_slots_ = 0, journal_vertices_ = 0;

    void
    save_tet(const TetId t)
    {
      if (t < journal_slots_)
        saved_tets_.push_back({t, records_[t], tet_flags_[t]});
    }
    void
    save_vertex(const VertexId v)
    {
      if (v < journal_vertices_)
        saved_vertices_.push_back({v, points_[v], vertex_tet_[v]});
    }
  };
} // namespace intact
