#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/locate_in_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace intact
{
  namespace
  {
    Point3
    sub(const Point3 &a, const Point3 &b)
    {
      return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    double
    dot(const Point3 &a, const Point3 &b)
    {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    /**
     * Barycentric coordinates (of a, b, c) of the point of triangle abc
     * closest to p, by the Voronoi regions of its vertices and edges.
     */
    std::array<double, 3>
    closest_on_triangle(const Point3 &p, const Point3 &a, const Point3 &b, const Point3 &c)
    {
      const Point3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
      const double d1 = dot(ab, ap), d2 = dot(ac, ap);
      if (d1 <= 0 && d2 <= 0)
        return {1, 0, 0};
      const Point3 bp = sub(p, b);
      const double d3 = dot(ab, bp), d4 = dot(ac, bp);
      if (d3 >= 0 && d4 <= d3)
        return {0, 1, 0};
      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0 && d1 >= 0 && d3 <= 0)
        {
          const double v = d1 / (d1 - d3);
          return {1 - v, v, 0};
        }
      const Point3 cp = sub(p, c);
      const double d5 = dot(ab, cp), d6 = dot(ac, cp);
      if (d6 >= 0 && d5 <= d6)
        return {0, 0, 1};
      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0 && d2 >= 0 && d6 <= 0)
        {
          const double w = d2 / (d2 - d6);
          return {1 - w, 0, w};
        }
      const double va = d3 * d6 - d5 * d4;
      if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        {
          const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
          return {0, 1 - w, w};
        }
      const double denominator = va + vb + vc;
      if (!(denominator > 0)) // a degenerate triangle: fall back to a vertex
        return {1, 0, 0};
      const double v = vb / denominator, w = vc / denominator;
      return {1 - v - w, v, w};
    }

    double
    signed_volume(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &d)
    {
      const Point3 u = sub(b, a), v = sub(c, a), w = sub(d, a);
      return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
             u[2] * (v[0] * w[1] - v[1] * w[0]);
    }
  } // namespace

  TetLocator::TetLocator(const VolumeMesh &mesh)
    : mesh_(mesh)
  {
    if (mesh.tets.empty())
      return;
    Point3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
              std::numeric_limits<double>::max()};
    Point3 hi{-lo[0], -lo[1], -lo[2]};
    for (const auto &t : mesh.tets)
      for (const VertexId v : t)
        for (int d = 0; d < 3; ++d)
          {
            lo[d] = std::min(lo[d], mesh.points[v][d]);
            hi[d] = std::max(hi[d], mesh.points[v][d]);
          }
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
    double volume = 1;
    for (int d = 0; d < 3; ++d)
      volume *= std::max(hi[d] - lo[d], extent * 1e-3);
    // About one tet per cell, and never more than 2^24 cells.
    const double n = std::min<double>(mesh.tets.size(), 1 << 24);
    cell_size_ = std::cbrt(volume / n);
    origin_ = lo;
    for (int d = 0; d < 3; ++d)
      cells_[d] = std::max(1, std::min(1 << 12, static_cast<int>((hi[d] - lo[d]) / cell_size_) + 1));
    offsets_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
    // Two passes over the tets: count per cell, then fill (CSR).
    for (int pass = 0; pass < 2; ++pass)
      {
        if (pass == 1)
          {
            for (std::size_t c = 1; c < offsets_.size(); ++c)
              offsets_[c] += offsets_[c - 1];
            entries_.resize(offsets_.back());
          }
        std::vector<std::uint32_t> fill(pass == 1 ? offsets_.begin() : offsets_.end(), offsets_.end());
        for (TetId t = 0; t < mesh.tets.size(); ++t)
          {
            std::array<int, 3> a = cell_of(mesh.points[mesh.tets[t][0]]), b = a;
            for (unsigned int j = 1; j < 4; ++j)
              {
                const std::array<int, 3> c = cell_of(mesh.points[mesh.tets[t][j]]);
                for (int d = 0; d < 3; ++d)
                  a[d] = std::min(a[d], c[d]), b[d] = std::max(b[d], c[d]);
              }
            for (int i = a[0]; i <= b[0]; ++i)
              for (int j = a[1]; j <= b[1]; ++j)
                for (int k = a[2]; k <= b[2]; ++k)
                  {
                    const std::size_t c = index(i, j, k);
                    if (pass == 0)
                      ++offsets_[c + 1];
                    else
                      entries_[fill[c]++] = t;
                  }
          }
      }
  }

  std::array<int, 3>
  TetLocator::cell_of(const Point3 &p) const
  {
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d)
      {
        const double x = std::floor((p[d] - origin_[d]) / cell_size_);
        c[d] = std::isfinite(x) ? static_cast<int>(std::clamp(x, 0.0, double(cells_[d] - 1))) : 0;
      }
    return c;
  }

  std::size_t
  TetLocator::index(const int i, const int j, const int k) const
  {
    return (static_cast<std::size_t>(k) * cells_[1] + j) * cells_[0] + i;
  }

  double
  TetLocator::closest_in_tet(const TetId t, const Point3 &p, std::array<double, 4> &barycentric) const
  {
    const auto &v = mesh_.tets[t];
    double best = std::numeric_limits<double>::max();
    for (unsigned int f = 0; f < 4; ++f)
      {
        const unsigned int i = (f + 1) % 4, j = (f + 2) % 4, k = (f + 3) % 4;
        const std::array<double, 3> w =
          closest_on_triangle(p, mesh_.points[v[i]], mesh_.points[v[j]], mesh_.points[v[k]]);
        Point3 q{};
        for (int d = 0; d < 3; ++d)
          q[d] = w[0] * mesh_.points[v[i]][d] + w[1] * mesh_.points[v[j]][d] + w[2] * mesh_.points[v[k]][d];
        const Point3 e = sub(p, q);
        if (const double d2 = dot(e, e); d2 < best)
          {
            best = d2;
            barycentric = {0, 0, 0, 0};
            barycentric[i] = w[0], barycentric[j] = w[1], barycentric[k] = w[2];
          }
      }
    return best;
  }

  MeshLocation
  TetLocator::locate(const Point3 &p) const
  {
    MeshLocation result;
    if (mesh_.tets.empty())
      return result;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InvalidPointError(0, p);
    const std::array<int, 3> c = cell_of(p);
    // Inside: the cell of p lists every tet whose box holds p.
    for (std::uint32_t e = offsets_[index(c[0], c[1], c[2])]; e < offsets_[index(c[0], c[1], c[2]) + 1]; ++e)
      {
        const TetId t = entries_[e];
        const auto &v = mesh_.tets[t];
        const Point3 &a = mesh_.points[v[0]], &b = mesh_.points[v[1]], &cc = mesh_.points[v[2]],
                     &d = mesh_.points[v[3]];
        if (orient3d(p, b, cc, d) < 0 || orient3d(a, p, cc, d) < 0 || orient3d(a, b, p, d) < 0 ||
            orient3d(a, b, cc, p) < 0)
          continue;
        const double total = signed_volume(a, b, cc, d);
        std::array<double, 4> l{signed_volume(p, b, cc, d), signed_volume(a, p, cc, d), signed_volume(a, b, p, d),
                                signed_volume(a, b, cc, p)};
        for (double &x : l)
          x = std::clamp(x / total, 0.0, 1.0);
        const double sum = l[0] + l[1] + l[2] + l[3];
        for (double &x : l)
          x /= sum;
        result = {t, l, true, 0}; // the entries are in ascending order: the lowest
        break;
      }
    if (result.inside)
      return result;
    // Outside: grow rings of cells until no nearer tet can exist.
    double best = std::numeric_limits<double>::max();
    for (int r = 0;; ++r)
      {
        const double ring_distance = std::max(0.0, (r - 1) * cell_size_);
        if (ring_distance * ring_distance > best ||
            (r > cells_[0] && r > cells_[1] && r > cells_[2]))
          break;
        for (int i = c[0] - r; i <= c[0] + r; ++i)
          for (int j = c[1] - r; j <= c[1] + r; ++j)
            for (int k = c[2] - r; k <= c[2] + r; ++k)
              {
                if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r || i < 0 ||
                    j < 0 || k < 0 || i >= cells_[0] || j >= cells_[1] || k >= cells_[2])
                  continue;
                for (std::uint32_t e = offsets_[index(i, j, k)]; e < offsets_[index(i, j, k) + 1]; ++e)
                  {
                    std::array<double, 4> l{};
                    const TetId t = entries_[e];
                    const double d2 = closest_in_tet(t, p, l);
                    if (d2 < best || (d2 == best && t < result.tet))
                      {
                        best = d2;
                        result = {t, l, false, std::sqrt(d2)};
                      }
                  }
              }
      }
    return result;
  }
} // namespace intact
