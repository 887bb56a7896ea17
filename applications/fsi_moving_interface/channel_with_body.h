// The geometry of the FSI demo and of the remeshing benchmark: a channel
// (a box whose faces are regular grids of triangles) around a moving body
// (an ellipsoid made from a subdivided octahedron), and the body's
// prescribed motion.  Tags: 1 walls, 2 inlet (x = 0), 3 outlet (x = L),
// 4 the body, which is a hole in the fluid mesh.
#pragma once

#include <intact/mesh/surface_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace fsi
{
  using intact::Point3;
  using intact::VertexId;

  struct ChannelWithBody
  {
    intact::SurfaceMesh surface;
    /// The body's vertices and their positions at t = 0.
    std::vector<VertexId> body_vertices;
    std::vector<Point3> body_reference;
    Point3 body_centre{};
    Point3 channel{};
  };

  namespace detail
  {
    /// Adds a rectangle o + [0,1] u + [0,1] v as an nu x nv grid of
    /// triangle pairs; vertices are shared through @p index.
    inline void
    add_grid(ChannelWithBody &g, std::map<Point3, VertexId> &index, const Point3 &o, const Point3 &u,
             const Point3 &v, const int nu, const int nv, const int tag)
    {
      auto vertex = [&](const int i, const int j) {
        Point3 p;
        for (int d = 0; d < 3; ++d)
          p[d] = o[d] + u[d] * i / nu + v[d] * j / nv;
        auto [it, fresh] = index.emplace(p, static_cast<VertexId>(g.surface.points.size()));
        if (fresh)
          g.surface.points.push_back(p);
        return it->second;
      };
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j)
          {
            const VertexId a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
            g.surface.triangles.push_back({a, b, c});
            g.surface.triangles.push_back({a, c, d});
            g.surface.tags.push_back(tag);
            g.surface.tags.push_back(tag);
          }
    }

    /// An ellipsoid with semi-axes @p r around @p c: the octahedron
    /// subdivided @p levels times, projected on the ellipsoid.
    inline void
    add_ellipsoid(ChannelWithBody &g, const Point3 &c, const Point3 &r, const unsigned int levels)
    {
      using T = std::array<Point3, 3>;
      std::vector<T> tris;
      const Point3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, mx{-1, 0, 0}, my{0, -1, 0}, mz{0, 0, -1};
      tris = {{x, y, z}, {y, mx, z}, {mx, my, z}, {my, x, z}, {y, x, mz}, {mx, y, mz}, {my, mx, mz}, {x, my, mz}};
      auto unit = [](const Point3 &p) {
        const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        return Point3{p[0] / l, p[1] / l, p[2] / l};
      };
      for (unsigned int l = 0; l < levels; ++l)
        {
          std::vector<T> next;
          for (const T &t : tris)
            {
              auto mid = [&](int i, int j) {
                return unit({t[i][0] + t[j][0], t[i][1] + t[j][1], t[i][2] + t[j][2]});
              };
              const Point3 a = mid(0, 1), b = mid(1, 2), e = mid(2, 0);
              next.push_back({t[0], a, e});
              next.push_back({a, t[1], b});
              next.push_back({e, b, t[2]});
              next.push_back({a, b, e});
            }
          tris = std::move(next);
        }
      std::map<Point3, VertexId> index;
      for (const T &t : tris)
        {
          std::array<VertexId, 3> tri{};
          for (int i = 0; i < 3; ++i)
            {
              auto [it, fresh] = index.emplace(t[i], static_cast<VertexId>(g.surface.points.size()));
              if (fresh)
                {
                  const Point3 p{c[0] + r[0] * t[i][0], c[1] + r[1] * t[i][1], c[2] + r[2] * t[i][2]};
                  g.surface.points.push_back(p);
                  g.body_vertices.push_back(it->second);
                  g.body_reference.push_back(p);
                }
              tri[i] = it->second;
            }
          g.surface.triangles.push_back(tri);
          g.surface.tags.push_back(4);
        }
    }
  } // namespace detail

  /**
   * A channel [0, L] x [0, W] x [0, H] with faces gridded at spacing
   * @p h, around an ellipsoid of semi-axes (0.25, 0.12, 0.12) at
   * (1.5, W / 2, H / 2) subdivided @p levels times.
   */
  inline ChannelWithBody
  make_channel_with_body(const double L, const double W, const double H, const double h, const unsigned int levels)
  {
    ChannelWithBody g;
    g.channel = {L, W, H};
    std::map<Point3, VertexId> index;
    const int nx = std::max(1, int(std::lround(L / h))), ny = std::max(1, int(std::lround(W / h))),
              nz = std::max(1, int(std::lround(H / h)));
    detail::add_grid(g, index, {0, 0, 0}, {0, W, 0}, {0, 0, H}, ny, nz, 2);
    detail::add_grid(g, index, {L, 0, 0}, {0, W, 0}, {0, 0, H}, ny, nz, 3);
    detail::add_grid(g, index, {0, 0, 0}, {L, 0, 0}, {0, W, 0}, nx, ny, 1);
    detail::add_grid(g, index, {0, 0, H}, {L, 0, 0}, {0, W, 0}, nx, ny, 1);
    detail::add_grid(g, index, {0, 0, 0}, {L, 0, 0}, {0, 0, H}, nx, nz, 1);
    detail::add_grid(g, index, {0, W, 0}, {L, 0, 0}, {0, 0, H}, nx, nz, 1);
    g.body_centre = {1.5, W / 2, H / 2};
    detail::add_ellipsoid(g, g.body_centre, {0.25, 0.12, 0.12}, levels);
    return g;
  }

  /**
   * The body's prescribed motion at step @p n: a translation along the
   * channel (amplitude 0.6, period 40 steps) and across it (0.05, 25
   * steps), a rotation about z (a full turn in 30 steps) and a stretch
   * along the body's axis (up to 20 %, 20 steps), volume kept.  Fast: at
   * its peak the body moves 0.09 per step and its tips 0.06 more, more
   * than the element size next to it.
   */
  inline std::vector<Point3>
  body_positions(const ChannelWithBody &g, const unsigned int n)
  {
    const double pi = 3.14159265358979323846, t = n;
    const Point3 c{g.body_centre[0] + 0.6 * std::sin(2 * pi * t / 40),
                   g.body_centre[1] + 0.05 * std::sin(2 * pi * t / 25), g.body_centre[2]};
    const double angle = 2 * pi * t / 30, s = 1 + 0.2 * std::sin(2 * pi * t / 20), q = 1 / std::sqrt(s);
    std::vector<Point3> x;
    x.reserve(g.body_reference.size());
    for (const Point3 &X : g.body_reference)
      {
        const double a = s * (X[0] - g.body_centre[0]), b = q * (X[1] - g.body_centre[1]),
                     e = q * (X[2] - g.body_centre[2]);
        x.push_back({c[0] + std::cos(angle) * a - std::sin(angle) * b, c[1] + std::sin(angle) * a + std::cos(angle) * b,
                     c[2] + e});
      }
    return x;
  }
} // namespace fsi
