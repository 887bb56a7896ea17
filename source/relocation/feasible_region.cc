#include <intact/geometry/predicates.h>
#include <intact/relocation/feasible_region.h>

#include "geometry/exact_predicates.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace intact
{
  struct FeasibleRegionSolver::Glpk
  {
    glp_prob *lp = nullptr;
    glp_smcp parameters;
    std::vector<int> ia, ja;
    std::vector<double> ar;
  };

  FeasibleRegionSolver::FeasibleRegionSolver(const Method method)
    : method(method)
  {
    if (method != Method::glpk)
      return; // chebyshev_ball() needs no GLPK problem
    glpk = std::make_unique<Glpk>();
    glp_term_out(GLP_OFF); // the library never prints
    glpk->lp = glp_create_prob();
    glp_init_smcp(&glpk->parameters);
    glpk->parameters.msg_lev = GLP_MSG_OFF;
    glpk->parameters.meth = GLP_DUALP;
    // A star has tens of faces: a few hundred pivots are plenty, and a
    // degenerate LP must not cycle for ever (it then counts as locked).
    glpk->parameters.it_lim = 2000;
  }

  FeasibleRegionSolver::~FeasibleRegionSolver()
  {
    if (glpk)
      glp_delete_prob(glpk->lp);
  }

  namespace
  {
    /// Translation and scale that map the star's bounding box into [-1/2, 1/2]^3.
    struct Normalisation
    {
      Point3 centre{0, 0, 0};
      double scale = 0;

      std::array<double, 3>
      to_local(const Point3 &p) const
      {
        return {(p[0] - centre[0]) / scale, (p[1] - centre[1]) / scale, (p[2] - centre[2]) / scale};
      }
      Point3
      to_world(const std::array<double, 3> &x) const
      {
        return {centre[0] + scale * x[0], centre[1] + scale * x[1], centre[2] + scale * x[2]};
      }
    };

    Normalisation
    normalisation_of(const std::vector<const Point3 *> &points)
    {
      Point3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (const Point3 *p : points)
        for (int k = 0; k < 3; ++k)
          {
            lo[k] = std::min(lo[k], (*p)[k]);
            hi[k] = std::max(hi[k], (*p)[k]);
          }
      Normalisation n;
      for (int k = 0; k < 3; ++k)
        {
          n.centre[k] = 0.5 * (lo[k] + hi[k]);
          n.scale = std::max(n.scale, hi[k] - lo[k]);
        }
      return n;
    }

    std::array<double, 3>
    cross(const std::array<double, 3> &u, const std::array<double, 3> &v)
    {
      return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    }

    /// The half-space on the positive side of the oriented triangle, unit normal.
    HalfSpace
    half_space_of(const Normalisation &n, const Triangle3 &t)
    {
      const auto a = n.to_local(t[0]), b = n.to_local(t[1]), c = n.to_local(t[2]);
      auto normal = cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {c[0] - a[0], c[1] - a[1], c[2] - a[2]});
      const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      for (double &x : normal)
        x /= length;
      return {normal, normal[0] * a[0] + normal[1] * a[1] + normal[2] * a[2]};
    }

    /**
     * Vertices of {x : n_i . x >= offset_i}, a bounded region with x0
     * strictly inside, in local coordinates, by polarity: with slacks
     * s_i = n_i . x0 - offset_i > 0 the region is {y = x - x0 : q_i . y <= 1}
     * with q_i = -n_i / s_i, and its vertices are the poles of the facets of
     * the convex hull of the q_i.  The hull is CGAL's (exact predicates on
     * the doubles q_i); each pole solves a 3x3 system.  Poles of coplanar
     * hull triangles coincide up to rounding and are merged.
     */
    std::vector<std::array<double, 3>>
    region_vertices_3d(const std::vector<HalfSpace> &h, const std::array<double, 3> &x0)
    {
      using K = exact::Kernel;
      std::vector<K::Point_3> dual;
      dual.reserve(h.size());
      for (const HalfSpace &c : h)
        {
          const double slack = c.normal[0] * x0[0] + c.normal[1] * x0[1] + c.normal[2] * x0[2] - c.offset;
          const double q[3] = {-c.normal[0] / slack, -c.normal[1] / slack, -c.normal[2] / slack};
          // A centre that is not strictly inside in floating point (a region
          // thinner than rounding) has no usable polar: no vertices, and the
          // caller keeps the Chebyshev centre.
          if (!(slack > 0) || !std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
            return {};
          dual.emplace_back(q[0], q[1], q[2]);
        }
      CGAL::Surface_mesh<K::Point_3> hull;
      CGAL::convex_hull_3(dual.begin(), dual.end(), hull);
      std::vector<std::array<double, 3>> v;
      for (const auto f : hull.faces())
        {
          std::array<std::array<double, 3>, 3> q;
          int i = 0;
          for (const auto u : CGAL::vertices_around_face(hull.halfedge(f), hull))
            if (i < 3)
              {
                const auto &p = hull.point(u);
                q[i++] = {p.x(), p.y(), p.z()};
              }
          // Solve w . q_k = 1 (k = 0, 1, 2) by Cramer's rule.
          const auto d = cross(q[1], q[2]);
          const double det = q[0][0] * d[0] + q[0][1] * d[1] + q[0][2] * d[2];
          if (det == 0)
            continue;
          const auto c01 = cross(q[0], q[1]), c20 = cross(q[2], q[0]);
          std::array<double, 3> w;
          for (int k = 0; k < 3; ++k)
            w[k] = (d[k] + c20[k] + c01[k]) / det + x0[k];
          v.push_back(w);
        }
      // Merge poles that coincide up to rounding (relative to the unit box).
      std::sort(v.begin(), v.end());
      std::vector<std::array<double, 3>> merged;
      for (const auto &w : v)
        if (std::none_of(merged.begin(), merged.end(), [&](const std::array<double, 3> &m) {
              return std::abs(m[0] - w[0]) + std::abs(m[1] - w[1]) + std::abs(m[2] - w[2]) < 1e-12;
            }))
          merged.push_back(w);
      return merged;
    }

    /// Vertices of a 2D region: a square clipped by each half-plane in turn.
    std::vector<std::array<double, 3>>
    region_vertices_2d(const std::vector<HalfSpace> &h, const double box)
    {
      std::vector<std::array<double, 3>> poly = {{-box, -box, 0}, {box, -box, 0}, {box, box, 0}, {-box, box, 0}};
      for (const HalfSpace &s : h)
        {
          std::vector<std::array<double, 3>> out;
          auto value = [&](const std::array<double, 3> &x) {
            return s.normal[0] * x[0] + s.normal[1] * x[1] - s.offset;
          };
          for (std::size_t i = 0; i < poly.size(); ++i)
            {
              const auto &p = poly[i], &q = poly[(i + 1) % poly.size()];
              const double vp = value(p), vq = value(q);
              if (vp >= 0)
                out.push_back(p);
              if ((vp >= 0) != (vq >= 0))
                {
                  const double t = vp / (vp - vq);
                  out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), 0});
                }
            }
          poly = std::move(out);
        }
      return poly;
    }

    constexpr double default_box = 1.5; // the star lies in [-1/2, 1/2]^3
  } // namespace

  /*
   * The Chebyshev LP is  max r  s.t.  n_i . x - |n_i| r >= b_i  (faces and
   * box).  GLPK solves its dual instead,
   *
   *   min  sum -b_i w_i   s.t.  sum w_i n_i = 0,  sum w_i |n_i| = 1,  w >= 0,
   *
   * which has dim + 1 rows and one column per half-space: a basis of 4
   * instead of about 36, so each pivot is cheaper (measured: about twice as
   * fast on 30-face stars).  The primal solution is read off the row duals
   * pi of the dual: x = -pi_x, r = pi_r, r being also the optimum.
   */
  std::pair<std::array<double, 3>, double>
  FeasibleRegionSolver::chebyshev(const std::vector<HalfSpace> &h, const unsigned int dim,
                                  const std::array<double, 3> &lo, const std::array<double, 3> &hi)
  {
    std::vector<HalfSpace> all = h;
    for (unsigned int k = 0; k < dim; ++k)
      {
        if (!(lo[k] < hi[k]))
          return {{0, 0, 0}, -1.0}; // the box itself is empty or flat
        std::array<double, 3> e{0, 0, 0};
        e[k] = 1;
        all.push_back({e, lo[k]});
        e[k] = -1;
        all.push_back({e, -hi[k]});
      }
    if (method == Method::active_set)
      {
        std::array<double, 3> centre{0, 0, 0};
        for (unsigned int k = 0; k < dim; ++k)
          centre[k] = 0.5 * (lo[k] + hi[k]);
        const ChebyshevBall ball = chebyshev_ball(all, dim, centre);
        return {ball.centre, ball.radius};
      }
    glp_prob *lp = glpk->lp;
    glp_erase_prob(lp);
    glp_set_obj_dir(lp, GLP_MIN);
    const int n_rows = static_cast<int>(dim) + 1, n_cols = static_cast<int>(all.size());
    glp_add_rows(lp, n_rows);
    glp_add_cols(lp, n_cols);
    for (int k = 1; k < n_rows; ++k)
      glp_set_row_bnds(lp, k, GLP_FX, 0.0, 0.0);
    glp_set_row_bnds(lp, n_rows, GLP_FX, 1.0, 1.0);
    auto &ia = glpk->ia, &ja = glpk->ja;
    auto &ar = glpk->ar;
    ia.assign(1, 0);
    ja.assign(1, 0);
    ar.assign(1, 0.0);
    for (int j = 0; j < n_cols; ++j)
      {
        glp_set_col_bnds(lp, j + 1, GLP_LO, 0.0, 0.0);
        glp_set_obj_coef(lp, j + 1, -all[j].offset);
        double length = 0;
        for (unsigned int k = 0; k < dim; ++k)
          {
            length += all[j].normal[k] * all[j].normal[k];
            if (all[j].normal[k] != 0)
              {
                ia.push_back(int(k) + 1);
                ja.push_back(j + 1);
                ar.push_back(all[j].normal[k]);
              }
          }
        ia.push_back(n_rows);
        ja.push_back(j + 1);
        ar.push_back(std::sqrt(length));
      }
    glp_load_matrix(lp, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
    // Both problems are feasible and bounded (the box closes the region and
    // r may go negative), so anything but an optimum is GLPK failing.
    if (glp_simplex(lp, &glpk->parameters) != 0 || glp_get_status(lp) != GLP_OPT)
      return {{0, 0, 0}, std::nan("")};
    std::array<double, 3> x{0, 0, 0};
    for (unsigned int k = 0; k < dim; ++k)
      x[k] = -glp_get_row_dual(lp, int(k) + 1);
    return {x, glp_get_row_dual(lp, n_rows)};
  }

  FeasibleRegion
  FeasibleRegionSolver::solve(const StarBoundary &star, const bool with_vertices)
  {
    FeasibleRegion region;
    std::vector<const Point3 *> points;
    for (const auto *list : {&star.faces, &star.constraints})
      for (const Triangle3 &t : *list)
        for (const Point3 &p : t)
          points.push_back(&p);
    if (points.empty())
      {
        region.status = FeasibleRegion::Status::degenerate;
        region.reason = "the star has no faces";
        return region;
      }
    const Normalisation n = normalisation_of(points);
    std::vector<HalfSpace> h;
    for (std::size_t i = 0; i < star.faces.size() + star.constraints.size(); ++i)
      {
        const bool is_face = i < star.faces.size();
        const Triangle3 &t = is_face ? star.faces[i] : star.constraints[i - star.faces.size()];
        if (collinear(t[0], t[1], t[2]))
          {
            region.status = FeasibleRegion::Status::degenerate;
            region.reason = (is_face ? "face " : "constraint ") + std::to_string(i - (is_face ? 0 : star.faces.size())) +
                            " has zero area: its tet is flat wherever the point goes";
            return region;
          }
        h.push_back(half_space_of(n, t));
      }
    // The box bounds the columns of the LP; as half-spaces it is needed
    // only to close the region for its vertices.
    std::array<double, 3> lo{-default_box, -default_box, -default_box}, hi{default_box, default_box, default_box};
    if (star.box)
      for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::max(lo[k], ((*star.box)[0][k] - n.centre[k]) / n.scale);
          hi[k] = std::min(hi[k], ((*star.box)[1][k] - n.centre[k]) / n.scale);
        }
    const auto [x, r] = chebyshev(h, 3, lo, hi);
    for (int k = 0; k < 3; ++k) // the box closes the region for its vertices
      {
        std::array<double, 3> e{0, 0, 0};
        e[k] = 1;
        h.push_back({e, lo[k]});
        e[k] = -1;
        h.push_back({e, -hi[k]});
      }
    region.chebyshev_centre = n.to_world(x);
    region.inradius = r * n.scale;
    if (!(r > 0))
      {
        region.status = FeasibleRegion::Status::locked;
        region.reason = std::isnan(r) ? "the simplex method did not reach an optimum"
                        : r < 0       ? "the feasible region is empty"
                                      : "the feasible region has no interior";
        return region;
      }
    if (!is_valid_position(star, region.chebyshev_centre))
      {
        region.status = FeasibleRegion::Status::locked;
        region.reason = "the feasible region is too thin to hold a point in double precision (inradius " +
                        std::to_string(region.inradius) + ")";
        return region;
      }
    region.status = FeasibleRegion::Status::interior;
    if (with_vertices)
      for (const auto &v : region_vertices_3d(h, x))
        region.vertices.push_back(n.to_world(v));
    return region;
  }

  FeasibleRegion
  FeasibleRegionSolver::solve_polygon(const std::vector<Point3> &polygon, const bool with_vertices)
  {
    FeasibleRegion region;
    std::vector<const Point3 *> points;
    for (const Point3 &p : polygon)
      points.push_back(&p);
    if (polygon.size() < 3)
      {
        region.status = FeasibleRegion::Status::degenerate;
        region.reason = "a polygon needs three vertices";
        return region;
      }
    Normalisation n = normalisation_of(points);
    n.centre[2] = 0;
    std::vector<HalfSpace> h;
    for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        const auto a = n.to_local(polygon[i]), b = n.to_local(polygon[(i + 1) % polygon.size()]);
        std::array<double, 3> normal{-(b[1] - a[1]), b[0] - a[0], 0}; // left of a -> b
        const double length = std::hypot(normal[0], normal[1]);
        if (length == 0)
          {
            region.status = FeasibleRegion::Status::degenerate;
            region.reason = "edge " + std::to_string(i) + " has zero length";
            return region;
          }
        normal[0] /= length;
        normal[1] /= length;
        h.push_back({normal, normal[0] * a[0] + normal[1] * a[1]});
      }
    const auto [x, r] = chebyshev(h, 2, {-default_box, -default_box, 0}, {default_box, default_box, 0});
    region.chebyshev_centre = n.to_world(x);
    region.chebyshev_centre[2] = 0;
    region.inradius = r * n.scale;
    bool valid = r > 0; // false for NaN too
    for (std::size_t i = 0; i < polygon.size() && valid; ++i)
      valid = orient2d(polygon[i], polygon[(i + 1) % polygon.size()], region.chebyshev_centre) > 0;
    if (!valid)
      {
        region.status = FeasibleRegion::Status::locked;
        region.reason = r > 0 ? "the feasible region is too thin for double precision" : "the feasible region is empty";
        return region;
      }
    region.status = FeasibleRegion::Status::interior;
    if (with_vertices)
      for (const auto &v : region_vertices_2d(h, default_box))
        {
          Point3 w = n.to_world(v);
          w[2] = 0;
          region.vertices.push_back(w);
        }
    return region;
  }
} // namespace intact
