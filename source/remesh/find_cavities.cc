// Which tets a move spoilt, and the cavities grown around them.
#include "remesh_state.h"

#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>

#include <algorithm>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace intact::remesh
{
  std::vector<TetId>
  tets_of(const RemeshState &state, const std::vector<VertexId> &touched)
  {
    std::vector<TetId> tets;
    for (const VertexId v : touched)
      tets.insert(tets.end(), state.vertex_tets[v].begin(), state.vertex_tets[v].end());
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    return tets;
  }

  std::vector<TetId>
  bad_tets(const RemeshState &state, const std::vector<TetId> &candidates, const double threshold)
  {
    std::vector<TetId> bad;
    for (const TetId t : candidates)
      {
        const auto &v = state.tets[t];
        const auto &p = state.points;
        if (orient3d(p[v[0]], p[v[1]], p[v[2]], p[v[3]]) <= 0 ||
            min_dihedral_angle(p[v[0]], p[v[1]], p[v[2]], p[v[3]]) < threshold)
          bad.push_back(t);
      }
    return bad;
  }

  std::vector<TetId>
  free_vertex_stars(const RemeshState &state, const std::vector<TetId> &bad)
  {
    std::vector<VertexId> free;
    for (const TetId t : bad)
      for (const VertexId v : state.tets[t])
        if (v >= state.n_surface)
          free.push_back(v);
    std::sort(free.begin(), free.end());
    free.erase(std::unique(free.begin(), free.end()), free.end());
    std::vector<TetId> cavity = tets_of(state, free);
    cavity.insert(cavity.end(), bad.begin(), bad.end());
    std::sort(cavity.begin(), cavity.end());
    cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
    return cavity;
  }

  void
  grow_cavity(const RemeshState &state, std::vector<TetId> &cavity, const unsigned int layers)
  {
    std::unordered_set<TetId> in(cavity.begin(), cavity.end());
    std::vector<TetId> frontier = cavity;
    for (unsigned int layer = 0; layer < layers; ++layer)
      {
        std::vector<TetId> next;
        for (const TetId t : frontier)
          for (unsigned int f = 0; f < 4; ++f)
            if (const TetId n = state.neighbour(t, f); n != invalid_tet && in.insert(n).second)
              next.push_back(n);
        cavity.insert(cavity.end(), next.begin(), next.end());
        frontier = std::move(next);
      }
    std::sort(cavity.begin(), cavity.end());
  }

  std::vector<std::vector<TetId>>
  cavity_components(const RemeshState &state, const std::vector<TetId> &cavity)
  {
    std::unordered_set<TetId> left(cavity.begin(), cavity.end());
    std::vector<std::vector<TetId>> parts;
    for (const TetId seed : cavity)
      {
        if (!left.erase(seed))
          continue;
        std::vector<TetId> part{seed};
        for (std::size_t i = 0; i < part.size(); ++i)
          for (unsigned int f = 0; f < 4; ++f)
            if (const TetId n = state.neighbour(part[i], f); n != invalid_tet && left.erase(n))
              part.push_back(n);
        std::sort(part.begin(), part.end());
        parts.push_back(std::move(part));
      }
    return parts;
  }
} // namespace intact::remesh

namespace intact::remesh
{
  namespace
  {
    std::size_t
    find_root(std::vector<std::size_t> &parent, std::size_t i)
    {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    }

    /// Vertices of @p cavity's boundary where it is not a manifold: an
    /// edge of more than two boundary faces, or a vertex whose boundary
    /// faces make more than one fan.
    std::vector<VertexId>
    pinched_vertices(const RemeshState &state, const std::vector<TetId> &cavity)
    {
      std::unordered_set<TetId> in(cavity.begin(), cavity.end());
      std::vector<std::array<VertexId, 3>> faces;
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          if (const TetId n = state.neighbour(t, f); n == invalid_tet || !in.count(n))
            faces.push_back(state.oriented_face(t, f));
      std::unordered_map<VertexId, std::vector<std::size_t>> at; // faces at each vertex
      std::map<std::pair<VertexId, VertexId>, std::vector<std::size_t>> edges;
      for (std::size_t i = 0; i < faces.size(); ++i)
        for (unsigned int j = 0; j < 3; ++j)
          {
            at[faces[i][j]].push_back(i);
            const VertexId a = faces[i][j], b = faces[i][(j + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back(i);
          }
      std::vector<VertexId> pinched;
      std::vector<std::size_t> parent(faces.size());
      for (std::size_t i = 0; i < parent.size(); ++i)
        parent[i] = i;
      for (const auto &[e, list] : edges)
        {
          if (list.size() != 2)
            {
              pinched.push_back(e.first);
              pinched.push_back(e.second);
              continue;
            }
          parent[find_root(parent, list[0])] = find_root(parent, list[1]);
        }
      // Faces joined only through their edges at v: count v's fans.
      for (const auto &[v, list] : at)
        {
          std::vector<std::size_t> local(list.size());
          for (std::size_t i = 0; i < list.size(); ++i)
            local[i] = i;
          for (std::size_t i = 0; i < list.size(); ++i)
            for (std::size_t j = i + 1; j < list.size(); ++j)
              {
                unsigned int shared = 0;
                bool has_v_edge = false;
                for (const VertexId x : faces[list[i]])
                  if (std::find(faces[list[j]].begin(), faces[list[j]].end(), x) != faces[list[j]].end())
                    ++shared;
                has_v_edge = shared == 2; // both contain v, so the shared edge has v
                if (has_v_edge)
                  local[find_root(local, i)] = find_root(local, j);
              }
          std::size_t fans = 0;
          for (std::size_t i = 0; i < list.size(); ++i)
            fans += find_root(local, i) == i;
          if (fans > 1)
            pinched.push_back(v);
        }
      std::sort(pinched.begin(), pinched.end());
      pinched.erase(std::unique(pinched.begin(), pinched.end()), pinched.end());
      return pinched;
    }
  } // namespace

  bool
  close_cavity(const RemeshState &state, std::vector<TetId> &cavity, const unsigned int rounds)
  {
    for (unsigned int round = 0; round < rounds; ++round)
      {
        // A tet outside whose every neighbour is inside is a pocket: in.
        std::unordered_set<TetId> in(cavity.begin(), cavity.end());
        std::vector<TetId> pockets;
        for (const TetId t : cavity)
          for (unsigned int f = 0; f < 4; ++f)
            if (const TetId n = state.neighbour(t, f); n != invalid_tet && !in.count(n))
              {
                bool enclosed = true;
                for (unsigned int g = 0; g < 4 && enclosed; ++g)
                  if (const TetId m = state.neighbour(n, g); m != invalid_tet && !in.count(m))
                    enclosed = false;
                if (enclosed)
                  pockets.push_back(n);
              }
        const std::vector<VertexId> pinched = pinched_vertices(state, cavity);
        if (pinched.empty() && pockets.empty())
          return true;
        cavity.insert(cavity.end(), pockets.begin(), pockets.end());
        for (const VertexId v : pinched)
          cavity.insert(cavity.end(), state.vertex_tets[v].begin(), state.vertex_tets[v].end());
        std::sort(cavity.begin(), cavity.end());
        cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
      }
    return pinched_vertices(state, cavity).empty();
  }
} // namespace intact::remesh
