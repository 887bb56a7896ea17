#include <intact/mesh/pinched_vertices.h>

#include "base/union_find.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace intact
{
  using internal::find_root;

  std::vector<VertexId>
  pinched_vertices(const std::vector<std::array<VertexId, 3>> &faces)
  {
    std::unordered_map<VertexId, std::vector<std::size_t>> at; // faces at each vertex
    std::map<std::pair<VertexId, VertexId>, std::size_t> edges;  // triangles per edge
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (unsigned int j = 0; j < 3; ++j)
        {
          at[faces[i][j]].push_back(i);
          const VertexId a = faces[i][j], b = faces[i][(j + 1) % 3];
          ++edges[{std::min(a, b), std::max(a, b)}];
        }
    std::vector<VertexId> pinched;
    for (const auto &[e, n] : edges)
      if (n != 2)
        {
          pinched.push_back(e.first);
          pinched.push_back(e.second);
        }
    // The triangles at v joined through their edges at v: v's fans.
    for (const auto &[v, list] : at)
      {
        std::vector<std::size_t> parent(list.size());
        for (std::size_t i = 0; i < list.size(); ++i)
          parent[i] = i;
        for (std::size_t i = 0; i < list.size(); ++i)
          for (std::size_t j = i + 1; j < list.size(); ++j)
            {
              unsigned int shared = 0; // both contain v: two shared vertices make an edge at v
              for (const VertexId x : faces[list[i]])
                shared += std::find(faces[list[j]].begin(), faces[list[j]].end(), x) != faces[list[j]].end();
              if (shared == 2)
                parent[find_root(parent, i)] = find_root(parent, j);
            }
        std::size_t fans = 0;
        for (std::size_t i = 0; i < list.size(); ++i)
          fans += find_root(parent, i) == i;
        if (fans > 1)
          pinched.push_back(v);
      }
    std::sort(pinched.begin(), pinched.end());
    pinched.erase(std::unique(pinched.begin(), pinched.end()), pinched.end());
    return pinched;
  }
} // namespace intact
