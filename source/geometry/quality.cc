#include <intact/geometry/quality.h>

#include <cmath>

namespace intact
{
  double
  signed_volume(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    return (ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx)) / 6.0;
  }

  double
  gamma_quality(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Point3 *p[4] = {&a, &b, &c, &d};
    double sum = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        for (int k = 0; k < 3; ++k)
          {
            const double e = (*p[i])[k] - (*p[j])[k];
            sum += e * e;
          }
    if (sum == 0)
      return 0;
    return 72.0 * std::sqrt(3.0) * signed_volume(a, b, c, d) / (sum * std::sqrt(sum));
  }
} // namespace intact
