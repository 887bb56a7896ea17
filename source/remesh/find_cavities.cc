// Which tets a move spoilt, and the cavities grown around them.
#include "remesh_state.h"

#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/pinched_vertices.h>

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
    /// Vertices of @p cavity's boundary where it is not a manifold.
    std::vector<VertexId>
    pinched_vertices(const RemeshState &state, const std::vector<TetId> &cavity)
    {
      std::unordered_set<TetId> in(cavity.begin(), cavity.end());
      std::vector<std::array<VertexId, 3>> faces;
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          if (const TetId n = state.neighbour(t, f); n == invalid_tet || !in.count(n))
            faces.push_back(state.oriented_face(t, f));
      return intact::pinched_vertices(faces);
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
