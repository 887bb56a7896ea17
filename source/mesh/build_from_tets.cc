#include <intact/geometry/order_around_edge.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/build_from_tets.h>

#include "base/assert.h"

#include <algorithm>
#include <utility>

namespace intact
{
  InvalidTetListError::InvalidTetListError(const std::string &what, std::vector<std::size_t> tets_)
    : Error(what)
    , tets(std::move(tets_))
  {}

  namespace
  {
    struct FaceKey
    {
      std::array<VertexId, 3> v; // sorted
      FaceRef face;
    };

    std::array<VertexId, 3>
    sorted3(VertexId a, VertexId b, VertexId c)
    {
      std::array<VertexId, 3> k{a, b, c};
      std::sort(k.begin(), k.end());
      return k;
    }

    /**
     * Sorts @p keys by vertex key, then face: a counting sort on the
     * smallest vertex, then a sort of each bucket, which holds a few tens of
     * faces.  The order is the one std::sort gives with the same
     * comparison; one sort of all the faces cost more (3% of a whole run
     * on boot.obj, where refinement builds its mesh from the recovery's).
     */
    void
    sort_keys(std::vector<FaceKey> &keys, const std::size_t n_vertices)
    {
      std::vector<std::size_t> start(n_vertices + 1, 0);
      for (const FaceKey &k : keys)
        ++start[k.v[0] + 1];
      for (std::size_t v = 0; v < n_vertices; ++v)
        start[v + 1] += start[v];
      std::vector<FaceKey> sorted(keys.size());
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (const FaceKey &k : keys)
        sorted[next[k.v[0]]++] = k;
      const auto less = [](const FaceKey &a, const FaceKey &b) { return a.v != b.v ? a.v < b.v : a.face < b.face; };
      for (std::size_t v = 0; v < n_vertices; ++v)
        std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1], less);
      keys.swap(sorted);
    }

    /**
     * Links the ghost faces keys[i, j) of one boundary edge (a, b) that more
     * than two boundary faces share, as where two solids touch along an
     * edge: sorted round the edge (exactly), the faces alternate between
     * the two sides of a solid sector and of an exterior wedge, and each
     * ghost face is linked to the one across its exterior wedge, so that
     * the ring round the edge, and the star of each end, stay connected.
     * Returns false if the faces do not alternate so (overlapping tets).
     */
    bool
    link_ghosts_round_edge(TetMesh &mesh, const std::vector<FaceKey> &keys, const std::size_t i, const std::size_t j)
    {
      const VertexId a = keys[i].v[0], b = keys[i].v[1];
      std::vector<Point3> apexes;
      std::vector<bool> solid_after;
      for (std::size_t k = i; k < j; ++k)
        {
          const TetId ghost = tet_of(keys[k].face);
          const FaceRef real = mesh.neighbor(ghost, mesh.local_index(ghost, infinite_vertex));
          const Point3 &c = mesh.point(mesh.vertex(ghost, face_of(keys[k].face)));
          const Point3 &d = mesh.point(mesh.vertex(tet_of(real), face_of(real)));
          apexes.push_back(c);
          solid_after.push_back(orient3d(mesh.point(a), mesh.point(b), c, d) > 0);
        }
      const std::vector<std::size_t> order = order_around_edge(mesh.point(a), mesh.point(b), apexes);
      const std::size_t n = order.size();
      // Start at a face whose solid lies before it: the wedges are then the
      // pairs (0, 1), (2, 3), ... of the order from there.
      std::size_t start = 0;
      while (start < n && solid_after[order[start]])
        ++start;
      if (start == n)
        return false;
      for (std::size_t k = 0; k < n; k += 2)
        {
          const std::size_t p = order[(start + k) % n], q = order[(start + k + 1) % n];
          const std::size_t next = order[(start + k + 2) % n];
          if (solid_after[p] || !solid_after[q] || solid_after[next])
            return false;
          mesh.link(keys[i + p].face, keys[i + q].face);
        }
      return true;
    }

    /// Links faces that share a sorted vertex key; returns the unmatched ones.
    std::vector<FaceRef>
    link_matching_faces(TetMesh &mesh, std::vector<FaceKey> &keys, const bool ghosts)
    {
      sort_keys(keys, mesh.n_vertices());
      std::vector<FaceRef> unmatched;
      for (std::size_t i = 0; i < keys.size();)
        {
          std::size_t j = i + 1;
          while (j < keys.size() && keys[j].v == keys[i].v)
            ++j;
          if (j - i == 1)
            unmatched.push_back(keys[i].face);
          else if (j - i == 2)
            mesh.link(keys[i].face, keys[i + 1].face);
          else if (!ghosts || (j - i) % 2 != 0 || !link_ghosts_round_edge(mesh, keys, i, j))
            {
              std::vector<std::size_t> involved;
              for (std::size_t k = i; k < j; ++k)
                {
                  // A ghost stands for the real tet behind its finite face.
                  TetId t = tet_of(keys[k].face);
                  for (unsigned int f = 0; f < 4; ++f)
                    if (mesh.vertex(t, f) == infinite_vertex)
                      t = tet_of(mesh.neighbor(t, f));
                  involved.push_back(t);
                }
              std::sort(involved.begin(), involved.end());
              involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
              throw InvalidTetListError(ghosts ? "boundary edge " + std::to_string(keys[i].v[0]) + "-" +
                                                   std::to_string(keys[i].v[1]) + " is shared by " +
                                                   std::to_string(j - i) +
                                                   " boundary faces that do not alternate between solid and "
                                                   "exterior round it (tets overlap there)"
                                               : "a face is shared by " + std::to_string(j - i) + " tets",
                                        involved);
            }
          i = j;
        }
      return unmatched;
    }
  } // namespace

  TetMesh
  build_from_tets(const std::vector<Point3> &points, const std::vector<std::array<VertexId, 4>> &tets)
  {
    TetMesh mesh;
    mesh.reserve(points.size(), tets.size() + tets.size() / 2 + 16);
    for (const Point3 &p : points)
      mesh.add_vertex(p);

    std::vector<FaceKey> keys;
    keys.reserve(4 * tets.size());
    for (std::size_t i = 0; i < tets.size(); ++i)
      {
        std::array<VertexId, 4> v = tets[i];
        for (const VertexId x : v)
          if (x >= points.size())
            throw InvalidTetListError("tet " + std::to_string(i) + " names vertex " + std::to_string(x) +
                                        " of " + std::to_string(points.size()),
                                      {i});
        const int o = orient3d(points[v[0]], points[v[1]], points[v[2]], points[v[3]]);
        if (o == 0)
          throw InvalidTetListError("tet " + std::to_string(i) + " is flat (zero volume)", {i});
        if (o < 0)
          std::swap(v[2], v[3]);
        const TetId t = mesh.create_tet(v[0], v[1], v[2], v[3]);
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &fv = tet_numbering::face_vertex[f];
            keys.push_back({sorted3(v[fv[0]], v[fv[1]], v[fv[2]]), make_face(t, f)});
            mesh.set_vertex_tet(v[f], t);
          }
      }
    const std::vector<FaceRef> boundary = link_matching_faces(mesh, keys, false);

    // One ghost per boundary face: the real tet with the opposite vertex
    // replaced by infinity and two vertices swapped, so that the ghost lies
    // on the other side of the face.
    keys.clear();
    for (const FaceRef r : boundary)
      {
        std::array<VertexId, 4> g = mesh.tet(tet_of(r));
        g[face_of(r)] = infinite_vertex;
        const unsigned int a = (face_of(r) + 1) & 3u, b = (face_of(r) + 2) & 3u;
        std::swap(g[a], g[b]);
        const TetId ghost = mesh.create_tet(g[0], g[1], g[2], g[3]);
        mesh.link(r, make_face(ghost, face_of(r)));
        for (unsigned int f = 0; f < 4; ++f)
          if (f != face_of(r))
            {
              const auto &fv = tet_numbering::face_vertex[f];
              keys.push_back({sorted3(g[fv[0]], g[fv[1]], g[fv[2]]), make_face(ghost, f)});
            }
      }
    // The boundary of a set of tets is a 2-cycle: every boundary edge lies
    // in an even number of boundary faces, so no ghost face stays unmatched
    // once the edges of 4 or more faces have been linked round the edge.
    const std::vector<FaceRef> open = link_matching_faces(mesh, keys, true);
    Assert(open.empty(), dealii::ExcInternalError());
    (void)open;
    return mesh;
  }
} // namespace intact
