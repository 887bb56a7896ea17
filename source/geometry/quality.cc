#include <intact/geometry/quality.h>

#include "base/assert.h"
#include "geometry/vector_arithmetic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace intact
{
  namespace
  {
    using Vec = internal::Vec3;
    using internal::cross;
    using internal::dot;
    using internal::norm;
    using internal::sub;

    /// Squared lengths of the six edges, in tet_numbering::edge_vertex order.
    std::array<double, 6>
    squared_edges(const Point3 *p[4])
    {
      constexpr int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
      std::array<double, 6> l;
      for (int e = 0; e < 6; ++e)
        {
          const Vec d = sub(*p[edge[e][0]], *p[edge[e][1]]);
          l[e] = dot(d, d);
        }
      return l;
    }

    /// Area vector of the face opposite vertex i, pointing out of the tet when it is positive.
    Vec
    outward_area_vector(const Point3 *p[4], const int i)
    {
      // Faces listed with the opposite vertex on their positive side
      // (mesh/tet_mesh.h); reversed, they point away from it.
      constexpr int face[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
      return internal::half_minus_cross(sub(*p[face[i][1]], *p[face[i][0]]), sub(*p[face[i][2]], *p[face[i][0]]));
    }
  } // namespace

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
    for (const double l : squared_edges(p))
      sum += l;
    if (sum == 0)
      return 0;
    return 72.0 * std::sqrt(3.0) * signed_volume(a, b, c, d) / (sum * std::sqrt(sum));
  }

  double
  edge_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Point3 *p[4] = {&a, &b, &c, &d};
    const auto l = squared_edges(p);
    const double longest = *std::max_element(l.begin(), l.end());
    return longest == 0 ? 0 : std::sqrt(*std::min_element(l.begin(), l.end()) / longest);
  }

  Point3
  circumcenter(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Vec u = sub(b, a), v = sub(c, a), w = sub(d, a);
    const Vec vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
    const double den = 2.0 * dot(u, vw);
    const double lu = dot(u, u), lv = dot(v, v), lw = dot(w, w);
    Point3 x;
    for (int k = 0; k < 3; ++k)
      x[k] = a[k] + (lu * vw[k] + lv * wu[k] + lw * uv[k]) / den;
    return x;
  }

  double
  radius_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Point3 *p[4] = {&a, &b, &c, &d};
    const double volume = signed_volume(a, b, c, d);
    if (!(volume > 0))
      return 0;
    double area = 0;
    for (int i = 0; i < 4; ++i)
      area += norm(outward_area_vector(p, i));
    const double inradius = 3.0 * volume / area;
    const double circumradius = norm(sub(circumcenter(a, b, c, d), a));
    return std::isfinite(circumradius) && circumradius > 0 ? 3.0 * inradius / circumradius : 0;
  }

  std::array<double, 6>
  dihedral_angles(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Point3 *p[4] = {&a, &b, &c, &d};
    std::array<Vec, 4> n;
    for (int i = 0; i < 4; ++i)
      n[i] = outward_area_vector(p, i);
    // The edge (i, j) is shared by the faces opposite the other two vertices.
    constexpr int other[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
    std::array<double, 6> angle;
    for (int e = 0; e < 6; ++e)
      {
        const Vec &m = n[other[e][0]], &q = n[other[e][1]];
        const double den = norm(m) * norm(q);
        const double cosine = den > 0 ? std::clamp(-dot(m, q) / den, -1.0, 1.0) : 1.0;
        angle[e] = std::acos(cosine) * 180.0 / std::numbers::pi;
      }
    if (!(signed_volume(a, b, c, d) > 0))
      angle.fill(0.0); // a flat or inverted tet has no interior angle to speak of
    return angle;
  }

  double
  min_dihedral_angle(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    return dihedral_degrees(min_dihedral_cosine(a, b, c, d));
  }

  double
  dihedral_degrees(const double cosine)
  {
    return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  }

  double
  min_dihedral_cosine(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    // The smallest angle has the largest cosine: one arccosine, not six
    // (this runs for every tet the optimisation looks at).
    if (!(signed_volume(a, b, c, d) > 0))
      return 1.0;
    const Point3 *p[4] = {&a, &b, &c, &d};
    std::array<Vec, 4> n;
    std::array<double, 4> length;
    for (int i = 0; i < 4; ++i)
      {
        n[i] = outward_area_vector(p, i);
        length[i] = norm(n[i]);
      }
    return internal::largest_dihedral_cosine(n, length);
  }

  namespace
  {
    /// has_dihedral_below() for each of @p cos_bounds, on one set of face
    /// normals; the answer for each bound is computed as it would be alone.
    template <std::size_t n_bounds>
    std::array<bool, n_bounds>
    dihedral_below(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d,
                   const std::array<double, n_bounds> &cos_bounds)
    {
      std::array<bool, n_bounds> below;
      below.fill(true);
      if (!(signed_volume(a, b, c, d) > 0))
        return below;
      const Point3 *p[4] = {&a, &b, &c, &d};
      std::array<Vec, 4> n;
      std::array<double, 4> length2;
      for (int i = 0; i < 4; ++i)
        {
          n[i] = outward_area_vector(p, i);
          length2[i] = dot(n[i], n[i]);
        }
      // cos = -n_i.n_j / (|n_i| |n_j|) > cos_bound >= 0, squared.
      std::array<double, n_bounds> c2;
      for (std::size_t k = 0; k < n_bounds; ++k)
        c2[k] = cos_bounds[k] * cos_bounds[k];
      below.fill(false);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          {
            const double den2 = length2[i] * length2[j];
            if (!(den2 > 0))
              {
                below.fill(true);
                return below;
              }
            const double minus_dot = -dot(n[i], n[j]);
            bool all = true;
            for (std::size_t k = 0; k < n_bounds; ++k)
              {
                below[k] = below[k] || (minus_dot > 0 && minus_dot * minus_dot > c2[k] * den2);
                all = all && below[k];
              }
            if (all)
              return below;
          }
      return below;
    }
  } // namespace

  bool
  has_dihedral_below(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d, const double cos_bound)
  {
    Assert(cos_bound >= 0, dealii::ExcMessage("bounds above 90 degrees are not supported"));
    return dihedral_below<1>(a, b, c, d, {cos_bound})[0];
  }

  std::array<bool, 2>
  has_dihedral_below(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d,
                     const std::array<double, 2> &cos_bounds)
  {
    Assert(cos_bounds[0] >= 0 && cos_bounds[1] >= 0,
           dealii::ExcMessage("bounds above 90 degrees are not supported"));
    return dihedral_below<2>(a, b, c, d, cos_bounds);
  }

  double
  radius_edge_ratio(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
  {
    const Point3 *p[4] = {&a, &b, &c, &d};
    const auto l = squared_edges(p);
    const double shortest = std::sqrt(*std::min_element(l.begin(), l.end()));
    const double r = norm(sub(circumcenter(a, b, c, d), a));
    if (!std::isfinite(r) || shortest == 0)
      return std::numeric_limits<double>::infinity();
    return r / shortest;
  }
} // namespace intact
