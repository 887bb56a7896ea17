#include <intact/geometry/quality.h>
#include <intact/optimization/climb_vertex.h>
#include <intact/relocation/star.h>
#include <intact/relocation/star_angles.h>

#include "optimization/interior_star.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace intact
{
  namespace
  {
    using Vec3 = std::array<double, 3>;

    double
    dot3(const Vec3 &a, const Vec3 &b)
    {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    Point3
    step_from(const Point3 &p, const double s, const Vec3 &d)
    {
      return {p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]};
    }

    /// The shortest distance from @p p to a corner of the star's faces.
    double
    shortest_edge(const StarBoundary &star, const Point3 &p)
    {
      double shortest = HUGE_VAL;
      for (const Triangle3 &f : star.faces)
        for (const Point3 &x : f)
          shortest = std::min(shortest, std::hypot(x[0] - p[0], x[1] - p[1], x[2] - p[2]));
      return shortest;
    }

    /**
     * The gradients, by central differences of step @p h, of the star's
     * dihedral angles that are within a twentieth of its smallest, @p worst
     * (degrees).  Each angle is one smooth function of p: the star's worst
     * angle is their minimum, and a step raises it if it raises them all.
     */
    std::vector<Vec3>
    active_gradients(const StarBoundary &star, const Point3 &p, const double worst, const double h)
    {
      std::vector<Vec3> gradients;
      for (const Triangle3 &f : star.faces)
        {
          const auto angles = dihedral_angles(f[0], f[1], f[2], p);
          for (unsigned int e = 0; e < 6; ++e)
            {
              if (!(angles[e] <= 1.05 * worst))
                continue;
              Vec3 g;
              for (unsigned int k = 0; k < 3; ++k)
                {
                  Point3 plus = p, minus = p;
                  plus[k] += h;
                  minus[k] -= h;
                  g[k] = (dihedral_angles(f[0], f[1], f[2], plus)[e] - dihedral_angles(f[0], f[1], f[2], minus)[e]) /
                         (2 * h);
                }
              gradients.push_back(g);
            }
        }
      return gradients;
    }

    /// The point of least norm on the affine hull of @p g[i] for i in the first @p n of @p subset (1 to
    /// 3), if it lies in their convex hull (no negative weight).
    std::optional<Vec3>
    affine_min_norm(const std::vector<Vec3> &g, const std::array<std::size_t, 3> &subset, const unsigned int n)
    {
      if (n == 1)
        return g[subset[0]];
      // Weights (1 - s - t, s, t) on g0 + s (g1 - g0) + t (g2 - g0): normal equations.
      const Vec3 &g0 = g[subset[0]];
      Vec3 u, w{0, 0, 0};
      for (unsigned int k = 0; k < 3; ++k)
        u[k] = g[subset[1]][k] - g0[k];
      if (n == 3)
        for (unsigned int k = 0; k < 3; ++k)
          w[k] = g[subset[2]][k] - g0[k];
      double s = 0, t = 0;
      if (n == 2)
        {
          const double uu = dot3(u, u);
          if (!(uu > 0))
            return std::nullopt;
          s = -dot3(g0, u) / uu;
        }
      else
        {
          const double uu = dot3(u, u), uw = dot3(u, w), ww = dot3(w, w), det = uu * ww - uw * uw;
          if (!(det > 1e-12 * uu * ww))
            return std::nullopt;
          const double bu = -dot3(g0, u), bw = -dot3(g0, w);
          s = (bu * ww - bw * uw) / det;
          t = (bw * uu - bu * uw) / det;
        }
      if (!(s >= 0 && t >= 0 && s + t <= 1))
        return std::nullopt; // outside the hull of the subset
      return Vec3{g0[0] + s * u[0] + t * w[0], g0[1] + s * u[1] + t * w[1], g0[2] + s * u[2] + t * w[2]};
    }

    /**
     * The direction of steepest ascent of the smallest of functions with
     * gradients @p g: the point of least norm of their convex hull (zero,
     * and no direction, where p is a local maximum).  In three dimensions
     * it lies on a face of at most three of the gradients.
     */
    std::optional<Vec3>
    ascent_direction(const std::vector<Vec3> &g)
    {
      std::optional<Vec3> best;
      double best_norm = HUGE_VAL;
      auto consider = [&](const std::array<std::size_t, 3> &subset, const unsigned int n) {
        const auto d = affine_min_norm(g, subset, n);
        if (!d)
          return;
        const double dd = dot3(*d, *d);
        if (!(dd < best_norm))
          return;
        for (const Vec3 &x : g)
          if (dot3(x, *d) < dd * (1 - 1e-9))
            return; // not the hull's nearest point: another gradient is nearer
        best = d;
        best_norm = dd;
      };
      const std::size_t n = g.size();
      for (std::size_t i = 0; i < n; ++i)
        {
          consider({i, 0, 0}, 1);
          for (std::size_t j = i + 1; j < n; ++j)
            {
              consider({i, j, 0}, 2);
              for (std::size_t k = j + 1; k < n; ++k)
                consider({i, j, k}, 3);
            }
        }
      if (!best || !(best_norm > 0))
        return std::nullopt;
      const double length = std::sqrt(best_norm);
      return Vec3{(*best)[0] / length, (*best)[1] / length, (*best)[2] / length};
    }

    /// The 26 unit directions towards the faces, edges and corners of a cube.
    std::array<Vec3, 26>
    compass_directions()
    {
      std::array<Vec3, 26> d{};
      unsigned int n = 0;
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = -1; z <= 1; ++z)
            if (x != 0 || y != 0 || z != 0)
              {
                const double length = std::sqrt(double(x * x + y * y + z * z));
                d[n++] = {x / length, y / length, z / length};
              }
      return d;
    }

    /**
     * Compass search from @p p: the best of the 26 steps of the current
     * length while one raises @p worst, the length halved when none does,
     * from a quarter of @p length down to 1/4096 of that.
     */
    void
    compass_search(const StarBoundary &star, StarAngles &angles, Point3 &p, double &worst, const double length,
                   const unsigned int max_steps)
    {
      static const std::array<Vec3, 26> directions = compass_directions();
      const double first_step = 0.25 * length;
      double step = first_step;
      for (unsigned int k = 0; k < max_steps && step > first_step / 4096; ++k)
        {
          Point3 best = p;
          double best_worst = worst, best_cosine = angles.cosine(p);
          for (const Vec3 &d : directions)
            {
              const Point3 q = step_from(p, step, d);
              // The first tet no better than the best so far rejects q
              // (StarAngles::exceeds()).  The floating-point volumes only
              // screen: the position is taken if exact orient3d agrees.
              if (angles.exceeds(q, best_worst, best_cosine) && is_valid_position(star, q))
                {
                  best = q;
                  best_cosine = angles.cosine(q);
                  best_worst = dihedral_degrees(best_cosine);
                }
            }
          if (best_worst > worst)
            {
              p = best;
              worst = best_worst;
            }
          else
            step *= 0.5;
        }
    }

    /**
     * Steepest ascent from @p p along ascent_direction(), each step the
     * longest of a quarter of @p length and its halvings that raises
     * @p worst.  It goes on where the compass stops: at a ridge where two
     * tets' angles are equal, the directions that raise both can lie
     * between the compass's.
     */
    void
    steepest_ascent(const StarBoundary &star, StarAngles &angles, Point3 &p, double &worst, const double length,
                    const unsigned int max_steps)
    {
      for (unsigned int k = 0; k < max_steps; ++k)
        {
          const std::vector<Vec3> g = active_gradients(star, p, worst, 1e-6 * length);
          if (g.empty() || g.size() > 12)
            return;
          const auto d = ascent_direction(g);
          if (!d)
            return;
          const double cosine = angles.cosine(p);
          bool moved = false;
          for (double s = 0.25 * length; s > 1e-9 * length && !moved; s *= 0.5)
            {
              const Point3 q = step_from(p, s, *d);
              if (angles.exceeds(q, worst, cosine) && is_valid_position(star, q))
                {
                  p = q;
                  worst = min_dihedral(star, q);
                  moved = true;
                }
            }
          if (!moved)
            return;
        }
    }
  } // namespace

  bool
  climb_vertex(TetMesh &mesh, const VertexId v, std::vector<TetId> &scratch, const unsigned int max_steps)
  {
    const std::optional<StarBoundary> interior = internal::interior_star(mesh, v, scratch);
    if (!interior)
      return false;
    const StarBoundary &star = *interior;
    const Point3 start = mesh.point(v);
    Point3 p = start;
    double worst = min_dihedral(star, p);
    const double length = shortest_edge(star, p);
    StarAngles angles(star);
    compass_search(star, angles, p, worst, length, max_steps);
    steepest_ascent(star, angles, p, worst, length, max_steps);
    if (p == start)
      return false;
    mesh.set_point(v, p);
    return true;
  }
} // namespace intact
