#include <intact/mesh/constraints.h>
#include <intact/recovery/relink_cavity.h>

#include "base/assert.h"

#include <algorithm>

namespace intact
{
  namespace
  {
    std::array<VertexId, 3>
    face_key(const TetMesh &mesh, const TetId t, const unsigned int f)
    {
      const auto &fv = tet_numbering::face_vertex[f];
      std::array<VertexId, 3> k{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
      std::sort(k.begin(), k.end());
      return k;
    }
  } // namespace

  namespace
  {
    /// A face as one tet lists it: sorted vertices and the parity of the sort.
    std::pair<std::array<VertexId, 3>, bool>
    oriented_key(std::array<VertexId, 3> k)
    {
      bool odd = false;
      for (int pass = 0; pass < 2; ++pass)
        for (int i = 0; i + 1 < 3; ++i)
          if (k[i] > k[i + 1])
            {
              std::swap(k[i], k[i + 1]);
              odd = !odd;
            }
      return {k, odd};
    }
  } // namespace

  bool
  cavity_pairs_up(const TetMesh &mesh, const std::vector<std::array<VertexId, 4>> &fresh,
                  const std::vector<FaceRef> &outside)
  {
    struct Side
    {
      std::array<VertexId, 3> key;
      bool odd, is_outside;
      bool
      operator<(const Side &o) const
      {
        return key < o.key;
      }
    };
    std::vector<Side> sides;
    for (const auto &t : fresh)
      for (const auto &fv : tet_numbering::face_vertex)
        {
          const auto [k, odd] = oriented_key({t[fv[0]], t[fv[1]], t[fv[2]]});
          sides.push_back({k, odd, false});
        }
    for (const FaceRef r : outside)
      {
        const auto &fv = tet_numbering::face_vertex[face_of(r)];
        const TetId t = tet_of(r);
        const auto [k, odd] = oriented_key({mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])});
        sides.push_back({k, odd, true});
      }
    std::sort(sides.begin(), sides.end());
    // Each face twice, at most once outside, and seen from its two sides
    // with opposite orientations (else a new tet is inside out).
    for (std::size_t i = 0; i < sides.size(); i += 2)
      if (i + 1 >= sides.size() || sides[i].key != sides[i + 1].key || (sides[i].is_outside && sides[i + 1].is_outside) ||
          sides[i].odd == sides[i + 1].odd || (i + 2 < sides.size() && sides[i + 2].key == sides[i].key))
        return false;
    return true;
  }

  void
  record_cavity(const TetMesh &mesh, const std::vector<TetId> &tets, std::vector<FaceRef> &outside,
                std::vector<std::array<VertexId, 3>> &constrained_faces,
                std::vector<std::array<VertexId, 2>> &constrained_edges)
  {
    outside.clear();
    constrained_faces.clear();
    constrained_edges.clear();
    for (const TetId t : tets)
      for (unsigned int f = 0; f < 4; ++f)
        {
          const FaceRef r = mesh.neighbor(t, f);
          if (std::find(tets.begin(), tets.end(), tet_of(r)) == tets.end())
            outside.push_back(r);
          if (is_face_constrained(mesh, make_face(t, f)))
            constrained_faces.push_back(face_key(mesh, t, f));
        }
    for (const TetId t : tets)
      for (unsigned int e = 0; e < 6; ++e)
        if (is_edge_constrained(mesh, t, e))
          {
            std::array<VertexId, 2> k{mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                      mesh.vertex(t, tet_numbering::edge_vertex[e][1])};
            std::sort(k.begin(), k.end());
            constrained_edges.push_back(k);
          }
  }

  namespace
  {
    /// Sorted vertex triples compared field by field: std::array's == is a
    /// call to memcmp, and this runs for every flip.
    bool
    same(const std::array<VertexId, 3> &a, const std::array<VertexId, 3> &b)
    {
      return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    bool
    before(const std::array<VertexId, 3> &a, const std::array<VertexId, 3> &b)
    {
      return a[0] != b[0] ? a[0] < b[0] : a[1] != b[1] ? a[1] < b[1] : a[2] < b[2];
    }
  } // namespace

  void
  relink_cavity(TetMesh &mesh, const std::vector<TetId> &new_tets, const std::vector<FaceRef> &outside,
                const std::vector<std::array<VertexId, 3>> &constrained_faces,
                const std::vector<std::array<VertexId, 2>> &constrained_edges)
  {
    struct Side
    {
      std::array<VertexId, 3> key;
      FaceRef face;
      bool is_new;
    };
    // Kept between calls: a flip relinks a handful of faces, and the
    // allocation cost more than the sort.
    thread_local std::vector<Side> sides;
    sides.clear();
    for (const TetId t : new_tets)
      for (unsigned int f = 0; f < 4; ++f)
        sides.push_back({face_key(mesh, t, f), make_face(t, f), true});
    for (const FaceRef r : outside)
      sides.push_back({face_key(mesh, tet_of(r), face_of(r)), r, false});
    std::sort(sides.begin(), sides.end(), [](const Side &a, const Side &b) {
      return !same(a.key, b.key) ? before(a.key, b.key) : a.face < b.face;
    });
    for (std::size_t i = 0; i + 1 < sides.size(); i += 2)
      {
        Assert(same(sides[i].key, sides[i + 1].key), dealii::ExcMessage("cavity faces do not pair up"));
        Assert(sides[i].is_new || sides[i + 1].is_new, dealii::ExcInternalError());
        mesh.link(sides[i].face, sides[i + 1].face);
      }
    for (const TetId t : new_tets)
      {
        std::uint16_t flags = mesh.flags(t);
        if (!constrained_faces.empty())
          for (unsigned int f = 0; f < 4; ++f)
            {
              const auto k = face_key(mesh, t, f);
              if (std::any_of(constrained_faces.begin(), constrained_faces.end(),
                              [&](const std::array<VertexId, 3> &c) { return same(c, k); }))
                flags |= TetMesh::constrained_face_0 << f;
            }
        if (!constrained_edges.empty())
          for (unsigned int e = 0; e < 6; ++e)
            {
              const VertexId a = mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                             b = mesh.vertex(t, tet_numbering::edge_vertex[e][1]);
              const VertexId lo = std::min(a, b), hi = std::max(a, b);
              if (std::any_of(constrained_edges.begin(), constrained_edges.end(),
                              [&](const std::array<VertexId, 2> &c) { return c[0] == lo && c[1] == hi; }))
                flags |= TetMesh::constrained_edge_0 << e;
            }
        mesh.set_flags(t, flags);
        for (unsigned int i = 0; i < 4; ++i)
          if (mesh.vertex(t, i) != infinite_vertex)
            mesh.set_vertex_tet(mesh.vertex(t, i), t);
      }
  }

  std::vector<TetId>
  replace_cavity(TetMesh &mesh, const std::vector<TetId> &cavity, const std::vector<std::array<VertexId, 4>> &fresh,
                 const std::vector<FaceRef> &outside, const std::vector<std::array<VertexId, 3>> &constrained_faces,
                 const std::vector<std::array<VertexId, 2>> &constrained_edges, const bool reuse_slots)
  {
    std::vector<TetId> made;
    if (!reuse_slots)
      {
        for (const TetId t : cavity)
          mesh.delete_tet(t);
        for (const auto &v : fresh)
          made.push_back(mesh.create_tet(v[0], v[1], v[2], v[3]));
        relink_cavity(mesh, made, outside, constrained_faces, constrained_edges);
        return made;
      }
    for (std::size_t i = 0; i < fresh.size(); ++i)
      if (i < cavity.size())
        {
          mesh.set_vertices(cavity[i], fresh[i]);
          mesh.set_flags(cavity[i], 0);
          made.push_back(cavity[i]);
        }
      else
        made.push_back(mesh.create_tet(fresh[i][0], fresh[i][1], fresh[i][2], fresh[i][3]));
    for (std::size_t i = fresh.size(); i < cavity.size(); ++i)
      mesh.delete_tet(cavity[i]);
    relink_cavity(mesh, made, outside, constrained_faces, constrained_edges);
    return made;
  }
} // namespace intact

