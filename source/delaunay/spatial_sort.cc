#include <intact/delaunay/spatial_sort.h>

#include "geometry/exact_predicates.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <utility>

namespace intact
{
  std::vector<std::uint32_t>
  spatial_sort_order(const std::vector<Point3> &points)
  {
    // Sorting (point, index) pairs rather than indices into the point
    // array: every comparison then reads the coordinates in place instead
    // of chasing an index to a random address (about twice as fast).
    using Item = std::pair<exact::CgalPoint, std::uint32_t>;
    std::vector<Item> items;
    items.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      items.emplace_back(exact::to_cgal(points[i]), static_cast<std::uint32_t>(i));
    using Map = CGAL::First_of_pair_property_map<Item>;
    using Traits = CGAL::Spatial_sort_traits_adapter_3<exact::Kernel, Map>;
    CGAL::spatial_sort(items.begin(), items.end(), Traits(Map()));
    std::vector<std::uint32_t> order;
    order.reserve(items.size());
    for (const Item &item : items)
      order.push_back(item.second);
    return order;
  }
} // namespace intact
