#include "remesh_state.h"

#include <algorithm>

namespace intact::remesh
{
  TetId
  RemeshState::neighbour(const TetId t, const unsigned int f) const
  {
    const auto &v = tets[t];
    VertexId a = v[(f + 1) % 4], b = v[(f + 2) % 4], c = v[(f + 3) % 4];
    // Search the shortest of the three lists.
    if (vertex_tets[b].size() < vertex_tets[a].size())
      std::swap(a, b);
    if (vertex_tets[c].size() < vertex_tets[a].size())
      std::swap(a, c);
    for (const TetId s : vertex_tets[a])
      {
        if (s == t)
          continue;
        const auto &w = tets[s];
        if (std::find(w.begin(), w.end(), b) != w.end() && std::find(w.begin(), w.end(), c) != w.end())
          return s;
      }
    return invalid_tet;
  }

  std::array<VertexId, 3>
  RemeshState::oriented_face(const TetId t, const unsigned int f) const
  {
    std::array<VertexId, 3> face{};
    unsigned int n = 0;
    for (unsigned int i = 0; i < 4; ++i)
      if (i != f)
        face[n++] = tets[t][i];
    // (i, j, k, f) is an odd permutation of (0, 1, 2, 3) for f = 0 and 2.
    if (f == 0 || f == 2)
      std::swap(face[1], face[2]);
    return face;
  }

  TetId
  RemeshState::add_tet(const std::array<VertexId, 4> &v, const int region)
  {
    TetId t;
    if (!free_tets.empty())
      {
        t = free_tets.back();
        free_tets.pop_back();
        tets[t] = v;
        regions[t] = region;
        alive[t] = 1;
      }
    else
      {
        t = static_cast<TetId>(tets.size());
        tets.push_back(v);
        regions.push_back(region);
        alive.push_back(1);
      }
    for (const VertexId x : v)
      vertex_tets[x].push_back(t);
    ++n_live;
    return t;
  }

  void
  RemeshState::remove_tet(const TetId t)
  {
    for (const VertexId x : tets[t])
      {
        auto &list = vertex_tets[x];
        list.erase(std::find(list.begin(), list.end(), t));
      }
    alive[t] = 0;
    free_tets.push_back(t);
    --n_live;
  }

  VertexId
  RemeshState::add_point(const Point3 &p)
  {
    if (!free_vertices.empty())
      {
        const VertexId v = free_vertices.back();
        free_vertices.pop_back();
        points[v] = p;
        return v;
      }
    points.push_back(p);
    vertex_tets.emplace_back();
    return static_cast<VertexId>(points.size() - 1);
  }
} // namespace intact::remesh
