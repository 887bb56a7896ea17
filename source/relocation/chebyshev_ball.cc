#include <intact/relocation/chebyshev_ball.h>

#include "base/assert.h"

#include <cmath>
#include <limits>

namespace intact
{
  namespace
  {
    /// At most three coordinates and the radius.
    constexpr unsigned int max_variables = 4;
    using Row = std::array<double, max_variables>;

    double
    dot(const Row &u, const Row &v)
    {
      return u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3];
    }

    /**
     * Solves G y = g for the k x k Gram matrix G of the active rows by
     * Cholesky's method; false when G is singular to working precision,
     * which would mean dependent active rows (the ratio test admits only
     * rows independent of the active ones, so this is rounding).
     */
    bool
    solve_gram(std::array<Row, max_variables> G, Row g, const unsigned int k, Row &y)
    {
      for (unsigned int j = 0; j < k; ++j)
        {
          const double scale = G[j][j];
          for (unsigned int p = 0; p < j; ++p)
            G[j][j] -= G[j][p] * G[j][p];
          if (!(G[j][j] > 1e-14 * scale))
            return false;
          G[j][j] = std::sqrt(G[j][j]);
          for (unsigned int i = j + 1; i < k; ++i)
            {
              for (unsigned int p = 0; p < j; ++p)
                G[i][j] -= G[i][p] * G[j][p];
              G[i][j] /= G[j][j];
            }
        }
      for (unsigned int i = 0; i < k; ++i) // L w = g
        {
          for (unsigned int p = 0; p < i; ++p)
            g[i] -= G[i][p] * g[p];
          g[i] /= G[i][i];
        }
      for (unsigned int i = k; i-- > 0;) // L^T y = w
        {
          for (unsigned int p = i + 1; p < k; ++p)
            g[i] -= G[p][i] * g[p];
          g[i] /= G[i][i];
        }
      y = g;
      return true;
    }

    /// The smallest signed distance from x to the planes of @p a and @p b (rows with r = 0).
    std::pair<double, std::size_t>
    nearest_plane(const std::vector<Row> &a, const std::vector<double> &b, const Row &x, const unsigned int dim)
    {
      std::pair<double, std::size_t> nearest{std::numeric_limits<double>::infinity(), a.size()};
      for (std::size_t i = 0; i < a.size(); ++i)
        {
          const double length = -a[i][dim];
          if (!(length > 0))
            continue; // a zero normal bounds nothing
          Row y = x;
          y[dim] = 0;
          const double distance = (dot(a[i], y) - b[i]) / length;
          if (distance < nearest.first)
            nearest = {distance, i};
        }
      return nearest;
    }

    /// One step of the active-set method; what it did.
    enum class Step
    {
      moved,
      dropped,
      optimal,
      failed,
    };

    /**
     * From z with the rows of @p active tight: the projection d of the
     * objective e_r onto the null space of the active rows.  If it is not
     * zero, moves along it to the first blocking row and makes that row
     * active; else the multipliers y of e_r = A_W^T y decide: all y <= 0 is
     * optimal (e_r is in the cone of the outward normals -a_i), otherwise
     * the row of the lowest index with y > 0 leaves.
     */
    Step
    active_set_step(const std::vector<Row> &a, const std::vector<double> &b, const unsigned int dim,
                    std::vector<std::size_t> &active, std::vector<char> &is_active, Row &z)
    {
      const unsigned int k = static_cast<unsigned int>(active.size());
      std::array<Row, max_variables> G{};
      Row g{}, y{};
      for (unsigned int i = 0; i < k; ++i)
        {
          for (unsigned int j = 0; j <= i; ++j)
            G[i][j] = G[j][i] = dot(a[active[i]], a[active[j]]);
          g[i] = a[active[i]][dim];
        }
      if (!solve_gram(G, g, k, y))
        return Step::failed;
      Row d{};
      d[dim] = 1;
      for (unsigned int i = 0; i < k; ++i)
        for (unsigned int v = 0; v < max_variables; ++v)
          d[v] -= y[i] * a[active[i]][v];
      const double norm_d = std::sqrt(dot(d, d));
      // With dim + 1 independent active rows the null space is {0}: what
      // is left of d is rounding.
      if (k < dim + 1 && norm_d > 1e-10)
        {
          double step = std::numeric_limits<double>::infinity();
          std::size_t enter = a.size();
          for (std::size_t i = 0; i < a.size(); ++i)
            {
              const double along = dot(a[i], d);
              // A row at a sine below 1e-6 from the null space is, when that
              // space is a line, all but dependent on the active rows, and
              // would make their Gram matrix singular (3torus.off: two faces
              // 1e-8 apart in angle).  It is not let in; the passes of
              // chebyshev_ball() take it up if it ends up the nearest plane.
              if (is_active[i] || !(along < -1e-6 * norm_d * std::sqrt(dot(a[i], a[i]))))
                continue;
              const double t = std::max(dot(a[i], z) - b[i], 0.0) / -along;
              if (t < step)
                {
                  step = t;
                  enter = i;
                }
            }
          if (enter == a.size())
            return Step::failed; // unbounded: the caller gave no box
          for (unsigned int v = 0; v < max_variables; ++v)
            z[v] += step * d[v];
          active.push_back(enter);
          is_active[enter] = 1;
          return Step::moved;
        }
      unsigned int leave = k;
      for (unsigned int i = 0; i < k; ++i)
        if (y[i] > 1e-12 && (leave == k || active[i] < active[leave]))
          leave = i;
      if (leave == k)
        return Step::optimal;
      is_active[active[leave]] = 0;
      active.erase(active.begin() + leave);
      return Step::dropped;
    }
  } // namespace

  ChebyshevBall
  chebyshev_ball(const std::vector<HalfSpace> &h, const unsigned int dim, const std::array<double, 3> &start)
  {
    Assert(dim >= 1 && dim <= 3, dealii::ExcMessage("chebyshev_ball() works in one to three dimensions"));
    ChebyshevBall ball;
    ball.radius = std::nan("");
    std::vector<Row> a(h.size(), Row{});
    std::vector<double> b(h.size());
    for (std::size_t i = 0; i < h.size(); ++i)
      {
        double length = 0;
        for (unsigned int k = 0; k < dim; ++k)
          {
            a[i][k] = h[i].normal[k];
            length += a[i][k] * a[i][k];
          }
        a[i][dim] = -std::sqrt(length);
        b[i] = h[i].offset;
      }
    Row z{};
    for (unsigned int k = 0; k < dim; ++k)
      z[k] = start[k];
    // Each step either rises or is a degenerate pivot, and Bland's rule
    // bounds the pivots; the limit is only against rounding.
    const unsigned int limit = 100 + 20 * static_cast<unsigned int>(a.size());
    std::vector<char> is_active(a.size(), 0);
    // A row nearly parallel to an active one is not let in, and may end up
    // the nearest plane (two triangles of a nearly flat face, 1e-8 apart in
    // angle: 3torus.off).  Then the method starts again from the centre it
    // reached, with that row active; the radius only grows.
    for (unsigned int pass = 0; pass < 4; ++pass)
      {
        const auto [r0, first] = nearest_plane(a, b, z, dim);
        if (first == a.size())
          return ball;
        if (pass > 0 && !(r0 < z[dim] - 1e-12))
          break;
        z[dim] = r0;
        std::fill(is_active.begin(), is_active.end(), 0);
        std::vector<std::size_t> active{first};
        is_active[first] = 1;
        Step s = Step::moved;
        for (; ball.steps < limit && s != Step::optimal; ++ball.steps)
          if ((s = active_set_step(a, b, dim, active, is_active, z)) == Step::failed)
            return ball;
        if (s != Step::optimal)
          return ball;
      }
    for (unsigned int k = 0; k < dim; ++k)
      ball.centre[k] = z[k];
    // The radius from the planes, not the accumulated z[dim].
    ball.radius = nearest_plane(a, b, z, dim).first;
    return ball;
  }
} // namespace intact
