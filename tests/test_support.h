/**
 * @file
 * Helpers shared by the test programs: point generators and properties
 * computed independently of the code under test.
 */
#pragma once

#include <intact/base/types.h>
#include <intact/mesh/surface_mesh.h>
#include <intact/mesh/tet_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <array>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace intact::testing
{
  inline std::vector<Point3>
  random_points(std::size_t n, unsigned seed, double scale = 1.0)
  {
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(0.0, scale);
    std::vector<Point3> p(n);
    for (auto &x : p)
      x = {u(g), u(g), u(g)};
    return p;
  }

  inline std::vector<Point3>
  grid_points(int nx, int ny, int nz, double h = 1.0)
  {
    std::vector<Point3> p;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          p.push_back({i * h, j * h, k * h});
    return p;
  }

  /// All integer points with x^2 + y^2 + z^2 == r2: exactly cospherical.
  inline std::vector<Point3>
  integer_sphere_points(int r2)
  {
    std::vector<Point3> p;
    int r = 0;
    while ((r + 1) * (r + 1) <= r2)
      ++r;
    for (int x = -r; x <= r; ++x)
      for (int y = -r; y <= r; ++y)
        for (int z = -r; z <= r; ++z)
          if (x * x + y * y + z * z == r2)
            p.push_back({double(x), double(y), double(z)});
    return p;
  }

  /// The real tets of a mesh as sorted coordinate quadruples: comparable
  /// across meshes whatever the vertex numbering.
  inline std::set<std::array<Point3, 4>>
  tets_by_coordinates(const TetMesh &mesh)
  {
    std::set<std::array<Point3, 4>> s;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        {
          std::array<Point3, 4> q;
          for (unsigned i = 0; i < 4; ++i)
            q[i] = mesh.point(mesh.vertex(t, i));
          std::sort(q.begin(), q.end());
          s.insert(q);
        }
    return s;
  }

  /**
   * Euler characteristic V - E + F - T of the real tets, counted from the
   * tet list alone: 1 for a triangulated ball.
   */
  inline long
  euler_characteristic(const TetMesh &mesh)
  {
    std::set<VertexId> vertices;
    std::set<std::array<VertexId, 2>> edges;
    std::set<std::array<VertexId, 3>> faces;
    long n_tets = 0;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      {
        if (mesh.is_deleted(t) || mesh.is_ghost(t))
          continue;
        ++n_tets;
        auto v = mesh.tet(t);
        std::sort(v.begin(), v.end());
        for (unsigned i = 0; i < 4; ++i)
          {
            vertices.insert(v[i]);
            for (unsigned j = i + 1; j < 4; ++j)
              {
                edges.insert({v[i], v[j]});
                for (unsigned k = j + 1; k < 4; ++k)
                  faces.insert({v[i], v[j], v[k]});
              }
          }
      }
    return long(vertices.size()) - long(edges.size()) + long(faces.size()) - n_tets;
  }
  /**
   * A closed, star-shaped triangle surface around the origin: the
   * octahedron subdivided @p levels times, each vertex pushed along its ray
   * to radius(direction).  Radii that vary make it non-convex.
   */
  template <typename Radius>
  SurfaceMesh
  radial_surface(unsigned int levels, Radius radius)
  {
    using V = std::array<double, 3>;
    std::vector<std::array<V, 3>> tris = {
      {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},   {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}},
      {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}, {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}},
      {{{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}},  {{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}},
      {{{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}}}, {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}};
    auto unit = [](V v) {
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      return V{v[0] / l, v[1] / l, v[2] / l};
    };
    for (unsigned int l = 0; l < levels; ++l)
      {
        std::vector<std::array<V, 3>> next;
        for (const auto &t : tris)
          {
            auto mid = [&](int i, int j) { return unit({t[i][0] + t[j][0], t[i][1] + t[j][1], t[i][2] + t[j][2]}); };
            const V a = mid(0, 1), b = mid(1, 2), c = mid(2, 0);
            next.push_back({t[0], a, c});
            next.push_back({a, t[1], b});
            next.push_back({c, b, t[2]});
            next.push_back({a, b, c});
          }
        tris = next;
      }
    SurfaceMesh s;
    std::map<V, VertexId> index;
    for (const auto &t : tris)
      {
        std::array<VertexId, 3> tri;
        for (int i = 0; i < 3; ++i)
          {
            auto [it, fresh] = index.emplace(t[i], VertexId(s.points.size()));
            if (fresh)
              {
                const double r = radius(t[i]);
                s.points.push_back({r * t[i][0], r * t[i][1], r * t[i][2]});
              }
            tri[i] = it->second;
          }
        s.triangles.push_back(tri);
        s.tags.push_back(0);
      }
    return s;
  }
  /// A non-convex radial surface with radii drawn in [0.3, 1] (seeded).
  inline SurfaceMesh
  bumpy_surface(unsigned int levels, unsigned int seed)
  {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0.3, 1.0);
    std::map<std::array<double, 3>, double> radii;
    return radial_surface(levels, [&](const std::array<double, 3> &d) {
      auto [it, fresh] = radii.emplace(d, 0.0);
      if (fresh)
        it->second = u(g);
      return it->second;
    });
  }

  /// The 8 triangles of a prism whose bottom is points 0, 1, 2 and top 3, 4, 5
  /// (each side quad split along the diagonal from i to 3 + i + 1).
  inline std::vector<std::array<VertexId, 3>>
  prism_triangles()
  {
    std::vector<std::array<VertexId, 3>> t = {{0, 2, 1}, {3, 4, 5}};
    for (VertexId i = 0; i < 3; ++i)
      {
        const VertexId j = (i + 1) % 3;
        t.push_back({i, j, VertexId(3 + j)});
        t.push_back({i, VertexId(3 + j), VertexId(3 + i)});
      }
    return t;
  }

  /// The index of @p p in @p points, appended if no equal point is there.
  inline VertexId
  welded_index(std::vector<Point3> &points, const Point3 &p)
  {
    const auto index = static_cast<VertexId>(std::find(points.begin(), points.end(), p) - points.begin());
    if (index == points.size())
      points.push_back(p);
    return index;
  }

  /// Appends the triangles @p tris over @p points to @p s, welding points
  /// equal to one already there into one vertex.
  inline void
  add_welded(SurfaceMesh &s, const std::vector<Point3> &points, const std::vector<std::array<VertexId, 3>> &tris)
  {
    std::vector<VertexId> id;
    for (const Point3 &p : points)
      id.push_back(welded_index(s.points, p));
    for (const auto &t : tris)
      s.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});
  }

  /// The 12 outward triangles of the box [lo, hi], welded into @p s.
  inline void
  add_welded_box(SurfaceMesh &s, const Point3 &lo, const Point3 &hi)
  {
    std::vector<Point3> p;
    for (int i = 0; i < 8; ++i)
      p.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
    add_welded(s, p,
               {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}});
  }

  /**
   * The unit cube with each face split into @p n x @p n squares, two
   * triangles each, outward: the structured faces of a CAD box.
   */
  inline SurfaceMesh
  grid_box(const int n)
  {
    SurfaceMesh s;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        {
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
              {
                std::vector<Point3> corner;
                for (const auto [di, dj] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
                  {
                    Point3 p{0, 0, 0};
                    p[axis] = side;
                    p[u] = double(i + di) / n;
                    p[v] = double(j + dj) / n;
                    corner.push_back(p);
                  }
                if (side == 1)
                  add_welded(s, corner, {{0, 1, 2}, {0, 2, 3}});
                else
                  add_welded(s, corner, {{0, 2, 1}, {0, 3, 2}});
              }
        }
    return s;
  }

  /**
   * Solids that touch along edges, as the parts of a CAD assembly do, in
   * one welded surface:
   * - "edge": two unit cubes sharing the edge x = y = 1 (four faces on it);
   * - "checkerboard": the four black cells of a 2 x 2 x 2 board, touching
   *   along six edges and all meeting at (1, 1, 1);
   * - "fan": three triangular prisms of 60 degrees round the z axis with
   *   gaps of 60 degrees between them (six faces on the axis).
   */
  inline SurfaceMesh
  touching_solids(const std::string &kind)
  {
    SurfaceMesh s;
    if (kind == "edge")
      {
        add_welded_box(s, {0, 0, 0}, {1, 1, 1});
        add_welded_box(s, {1, 1, 0}, {2, 2, 1});
      }
    else if (kind == "checkerboard")
      for (const Point3 &lo : std::vector<Point3>{{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}})
        add_welded_box(s, lo, {lo[0] + 1, lo[1] + 1, lo[2] + 1});
    else
      for (int k = 0; k < 3; ++k)
        {
          const double a = k * 2 * std::acos(-1.0) / 3, b = a + std::acos(-1.0) / 3;
          std::vector<Point3> p;
          for (const double z : {0.0, 1.0})
            {
              p.push_back({0, 0, z});
              p.push_back({std::cos(a), std::sin(a), z});
              p.push_back({std::cos(b), std::sin(b), z});
            }
          add_welded(s, p, prism_triangles());
        }
    return s;
  }
} // namespace intact::testing
