#include <intact/geometry/order_around_edge.h>
#include <intact/geometry/predicates.h>

#include "base/assert.h"

#include <algorithm>
#include <numeric>

namespace intact
{
  std::vector<std::size_t>
  order_around_edge(const Point3 &a, const Point3 &b, const std::vector<Point3> &apexes)
  {
    std::vector<std::size_t> order(apexes.size());
    std::iota(order.begin(), order.end(), 0);
    if (apexes.size() < 2)
      return order;
    const Point3 &first = apexes[0];
    // 0: the half-turn [0, pi) after the first half-plane; 1: [pi, 2 pi).
    // A point in the first one's plane lies at 0 when on its side of the
    // line (coplanar orientation), else at pi.
    std::vector<int> half(apexes.size());
    for (std::size_t i = 0; i < apexes.size(); ++i)
      {
        Assert(!collinear(a, b, apexes[i]), dealii::ExcMessage("an apex lies on the axis"));
        const int s = orient3d(a, b, first, apexes[i]);
        half[i] = s > 0 ? 0 : s < 0 ? 1 : coplanar_orientation(a, b, first, apexes[i]) > 0 ? 0 : 1;
      }
    // Within a half-turn the angle between two half-planes is below pi, so
    // orient3d orders them; at the same angle it is 0 and the sort stable.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      if (half[i] != half[j])
        return half[i] < half[j];
      return orient3d(a, b, apexes[i], apexes[j]) > 0;
    });
    return order;
  }
} // namespace intact
