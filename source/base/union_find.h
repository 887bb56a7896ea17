/**
 * @file
 * The root of a disjoint-set forest with path halving: counting the fans
 * around a vertex (input validation, pinched vertices of a cavity).
 * Private to the library.
 */
#pragma once

#include <cstddef>
#include <vector>

namespace intact::internal
{
  inline std::size_t
  find_root(std::vector<std::size_t> &parent, std::size_t i)
  {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }
} // namespace intact::internal
