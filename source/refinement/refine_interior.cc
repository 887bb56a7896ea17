#include <intact/delaunay/insert_point.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/refinement/refine_interior.h>

#include "delaunay/cavity.h"
#include "mesh/orient_replacing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace intact
{
  namespace
  {
    using internal::orient_replacing;

    double
    squared_distance(const Point3 &p, const Point3 &q)
    {
      return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
    }

    /// Is @p p inside the smallest ball through triangle (a, b, c)?  TetGen's
    /// encroachment test: such a point would make a thin tet on that face.
    bool
    encroaches(const Point3 &a, const Point3 &b, const Point3 &c, const Point3 &p)
    {
      const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      if (!(nn > 0))
        return true;
      const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      // centre = a + (uu (v x n) + vv (n x u)) / (2 |n|^2)
      const std::array<double, 3> vxn{v[1] * n[2] - v[2] * n[1], v[2] * n[0] - v[0] * n[2], v[0] * n[1] - v[1] * n[0]};
      const std::array<double, 3> nxu{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
      Point3 centre;
      for (int k = 0; k < 3; ++k)
        centre[k] = a[k] + (uu * vxn[k] + vv * nxu[k]) / (2 * nn);
      return squared_distance(p, centre) < squared_distance(a, centre);
    }

    struct Candidate
    {
      TetId tet;
      std::array<VertexId, 4> vertices;
    };

    class Refiner
    {
    public:
      Refiner(DomainMesh &domain, const RefinementOptions &options)
        : domain_(domain)
        , mesh_(domain.mesh)
        , options_(options)
        , sliver_cosine_(std::cos(std::min(options.sliver_bound, 90.0) * std::numbers::pi / 180.0))
      {
        workspace_.respect_constraints = true;
        // Refinement points lie inside the domain, so inside the box of the
        // mesh's points (insert_point() checks each): the box filters hold.
        internal::use_box_filters(workspace_, mesh_.points());
      }

      RefinementReport
      run();

    private:
      enum class Outcome
      {
        inserted,
        boundary,
        spacing,
      };

      bool
      is_bad(TetId t) const;
      TetId
      locate(const Point3 &p, TetId start);
      bool
      encroaches_near(const Point3 &p, TetId t) const;
      double
      spacing_ok(const Point3 &p, TetId t) const;
      Outcome
      refine_tet(TetId t);
      Outcome
      try_point(const Point3 &p, TetId t);
      std::size_t
      point_limit() const;

      DomainMesh &domain_;
      TetMesh &mesh_;
      const RefinementOptions &options_;
      /// The cosine of the sliver bound, for has_dihedral_below().
      double sliver_cosine_;
      RefinementReport report_;
      InsertWorkspace workspace_;
      std::uint32_t random_state_ = 0x2545F491u;
      VertexId spare_ = invalid_vertex;
      std::vector<Candidate> next_;
    };

    bool
    Refiner::is_bad(const TetId t) const
    {
      const VertexId *v = mesh_.vertices(t);
      const Point3 &a = mesh_.point(v[0]), &b = mesh_.point(v[1]), &c = mesh_.point(v[2]), &d = mesh_.point(v[3]);
      const double ratio = radius_edge_ratio(a, b, c, d);
      if (ratio > options_.radius_edge_bound)
        return true;
      // Slivers pass the radius-edge test; their circumcentre is near them,
      // so inserting it removes them (Shewchuk's sliver exudation by refinement).
      if (options_.sliver_bound > 0 && has_dihedral_below(a, b, c, d, sliver_cosine_))
        return true;
      if (options_.size > 0)
        {
          // Circumradius of the regular tet of edge h is 0.61 h; 0.75 h
          // leaves room so that tets near the target are not split.
          const Point3 x = circumcenter(a, b, c, d);
          return squared_distance(x, a) > 0.5625 * options_.size * options_.size;
        }
      return false;
    }

    /// A stochastic visibility walk that never crosses a constrained face:
    /// the tet holding @p p, or invalid_tet when a constraint is in the way.
    TetId
    Refiner::locate(const Point3 &p, TetId t)
    {
      FaceRef entered = invalid_face;
      for (unsigned int step = 0; step < 100000; ++step)
        {
          random_state_ ^= random_state_ << 13;
          random_state_ ^= random_state_ >> 17;
          random_state_ ^= random_state_ << 5;
          const unsigned int first = random_state_ & 3u;
          bool moved = false;
          for (unsigned int i = 0; i < 4 && !moved; ++i)
            {
              const unsigned int f = (first + i) & 3u;
              if (make_face(t, f) == entered || orient_replacing(mesh_, t, f, p) >= 0)
                continue;
              if (is_face_constrained(mesh_, make_face(t, f)))
                return invalid_tet;
              entered = mesh_.neighbor(t, f);
              t = tet_of(entered);
              moved = true;
            }
          if (!moved)
            return t;
        }
      return invalid_tet;
    }

    /// Does @p p encroach a constrained face of @p t or of its neighbours?
    bool
    Refiner::encroaches_near(const Point3 &p, const TetId t) const
    {
      const auto face_encroached = [&](const TetId u, const unsigned int f) {
        if (!is_face_constrained(mesh_, make_face(u, f)))
          return false;
        const auto &fv = tet_numbering::face_vertex[f];
        const VertexId *v = mesh_.vertices(u);
        if (v[fv[0]] == infinite_vertex || v[fv[1]] == infinite_vertex || v[fv[2]] == infinite_vertex)
          return false;
        const Point3 &a = mesh_.point(v[fv[0]]), &b = mesh_.point(v[fv[1]]), &c = mesh_.point(v[fv[2]]);
        if (!encroaches(a, b, c, p))
          return false;
        // Without a size, the size is graded from the boundary edges, and
        // a point in a face's diametral ball is nearer the face than that
        // size: Delaunay refinement's encroachment rule, where the face
        // may not be split, refuses the point.  On boot.obj this leaves
        // 35,249 points instead of 40,703 and raises the worst angle from
        // 0.995 to 3.78 degrees (doc/quality.md).  Only the faces of the
        // tet holding it and of that tet's neighbours are asked: checking
        // every constrained face the point's cavity reaches (tried in
        // session 12) refused so many points near the boundary that five
        // models fell below TetGen (helmet 5.50 -> 1.37 degrees).
        if (options_.size == 0)
          return true;
        // With a size finer than the boundary triangles every point near
        // them is in some diametral ball, and refusing them all would stop
        // the refinement at the first layer: such a point makes a tet on
        // the face, which is only refused if it is flat.
        const double angle = signed_volume(a, b, c, p) > 0 ? min_dihedral_angle(a, b, c, p)
                                                           : min_dihedral_angle(a, c, b, p);
        return !(angle >= std::max(5.0, options_.sliver_bound));
      };
      for (unsigned int f = 0; f < 4; ++f)
        {
          if (face_encroached(t, f))
            return true;
          const TetId u = tet_of(mesh_.neighbor(t, f));
          if (mesh_.is_ghost(u))
            continue;
          for (unsigned int g = 0; g < 4; ++g)
            if (face_encroached(u, g))
              return true;
        }
      return false;
    }

    /// The local size at @p p (barycentric in @p t) if no vertex of t or of
    /// its neighbours is nearer than min_spacing times it; else 0.
    double
    Refiner::spacing_ok(const Point3 &p, const TetId t) const
    {
      const VertexId *v = mesh_.vertices(t);
      double weight[4], total = 0;
      for (unsigned int i = 0; i < 4; ++i)
        {
          Point3 q[4] = {mesh_.point(v[0]), mesh_.point(v[1]), mesh_.point(v[2]), mesh_.point(v[3])};
          q[i] = p;
          weight[i] = std::max(0.0, signed_volume(q[0], q[1], q[2], q[3]));
          total += weight[i];
        }
      double h = 0;
      for (unsigned int i = 0; i < 4; ++i)
        h += (total > 0 ? weight[i] / total : 0.25) * domain_.vertex_size[v[i]];
      if (options_.size > 0)
        h = std::min(h, options_.size);
      const double limit = options_.min_spacing * options_.min_spacing * h * h;
      const auto far_enough = [&](const TetId u) {
        for (unsigned int i = 0; i < 4; ++i)
          {
            const VertexId w = mesh_.vertex(u, i);
            if (w != infinite_vertex && squared_distance(mesh_.point(w), p) < limit)
              return false;
          }
        return true;
      };
      if (!far_enough(t))
        return 0;
      for (unsigned int f = 0; f < 4; ++f)
        if (!far_enough(tet_of(mesh_.neighbor(t, f))))
          return 0;
      return options_.size > 0 ? options_.size : h;
    }

    Refiner::Outcome
    Refiner::try_point(const Point3 &p, const TetId t)
    {
      const TetId u = locate(p, t);
      if (u == invalid_tet || encroaches_near(p, u))
        return Outcome::boundary;
      const double h = spacing_ok(p, u);
      if (h == 0)
        return Outcome::spacing;
      VertexId v = spare_;
      if (v == invalid_vertex)
        v = mesh_.add_vertex(p);
      else
        mesh_.set_point(v, p);
      domain_.vertex_size.resize(mesh_.n_vertices(), 0.0);
      const InsertResult result = insert_point(mesh_, v, u, workspace_);
      if (result.status != InsertResult::Status::inserted)
        {
          spare_ = v;
          return Outcome::boundary;
        }
      spare_ = invalid_vertex;
      domain_.vertex_size[v] = h;
      for (const TetId n : workspace_.new_tets)
        if (!mesh_.is_ghost(n) && is_bad(n))
          next_.push_back({n, mesh_.tet(n)});
      return Outcome::inserted;
    }

    /**
     * The point a regular tet on face @p f of @p t would have as apex, on
     * t's side: for a tet flattened onto the boundary (its circumcentre far
     * away or outside) the one place a new point makes good tets.
     */
    Point3
    apex_above(const TetMesh &mesh, const TetId t, const unsigned int f, const double size, const double scale)
    {
      const auto &fv = tet_numbering::face_vertex[f];
      const Point3 &a = mesh.point(mesh.vertex(t, fv[0])), &b = mesh.point(mesh.vertex(t, fv[1])),
                   &c = mesh.point(mesh.vertex(t, fv[2]));
      const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      // (a, b, c) sees t's apex on its positive side: the normal u x w points there.
      const std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double edge = std::sqrt((squared_distance(a, b) + squared_distance(b, c) + squared_distance(c, a)) / 3);
      // Scaled: a regular tet's apex may crowd the far side of a thin part.
      const double height = scale * std::sqrt(2.0 / 3.0) * (size > 0 ? std::min(edge, size) : edge) / length;
      return {(a[0] + b[0] + c[0]) / 3 + height * n[0], (a[1] + b[1] + c[1]) / 3 + height * n[1],
              (a[2] + b[2] + c[2]) / 3 + height * n[2]};
    }

    /// The circumcentre (pulled in when far), points from it back toward
    /// the centroid, then the apexes above the tet's constrained faces.
    Refiner::Outcome
    Refiner::refine_tet(const TetId t)
    {
      const VertexId *v = mesh_.vertices(t);
      const Point3 &a = mesh_.point(v[0]), &b = mesh_.point(v[1]), &c = mesh_.point(v[2]), &d = mesh_.point(v[3]);
      const Point3 g{(a[0] + b[0] + c[0] + d[0]) / 4, (a[1] + b[1] + c[1] + d[1]) / 4, (a[2] + b[2] + c[2] + d[2]) / 4};
      double longest = 0;
      for (const auto &e : tet_numbering::edge_vertex)
        longest = std::max(longest, squared_distance(mesh_.point(v[e[0]]), mesh_.point(v[e[1]])));
      longest = std::sqrt(longest);
      Point3 x = circumcenter(a, b, c, d);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        x = g;
      const double far = std::sqrt(squared_distance(x, g));
      const double pull = far > 2 * longest ? 2 * longest / far : 1.0;
      std::array<Point3, 15> candidates;
      unsigned int n = 0;
      for (const double s : {1.0, 0.5, 0.25})
        candidates[n++] = {g[0] + pull * s * (x[0] - g[0]), g[1] + pull * s * (x[1] - g[1]),
                           g[2] + pull * s * (x[2] - g[2])};
      for (unsigned int f = 0; f < 4; ++f)
        if (is_face_constrained(mesh_, make_face(t, f)))
          {
            candidates[n++] = apex_above(mesh_, t, f, 0, 1.0);
            candidates[n++] = apex_above(mesh_, t, f, 0, 0.5);
            if (options_.size > 0)
              candidates[n++] = apex_above(mesh_, t, f, options_.size, 1.0);
          }
      Outcome outcome = Outcome::boundary;
      for (unsigned int i = 0; i < n && outcome != Outcome::inserted; ++i)
        {
          outcome = try_point(candidates[i], t);
          if (mesh_.is_deleted(t))
            break;
        }
      return outcome;
    }

    std::size_t
    Refiner::point_limit() const
    {
      if (options_.max_points > 0)
        return options_.max_points;
      std::size_t limit = 20 * mesh_.n_vertices() + 1000;
      if (options_.size > 0)
        {
          double volume = 0;
          for (TetId t = 0; t < mesh_.n_tet_slots(); ++t)
            if (!mesh_.is_deleted(t) && !mesh_.is_ghost(t))
              {
                const VertexId *v = mesh_.vertices(t);
                volume += signed_volume(mesh_.point(v[0]), mesh_.point(v[1]), mesh_.point(v[2]), mesh_.point(v[3]));
              }
          // A mesh of edge h has about 1.5 V / h^3 vertices; allow four times that.
          limit += static_cast<std::size_t>(std::min(1e9, 6.0 * volume / std::pow(options_.size, 3)));
        }
      return limit;
    }

    RefinementReport
    Refiner::run()
    {
      const std::size_t limit = point_limit();
      std::vector<Candidate> queue;
      for (TetId t = 0; t < mesh_.n_tet_slots(); ++t)
        if (!mesh_.is_deleted(t) && !mesh_.is_ghost(t) && is_bad(t))
          queue.push_back({t, mesh_.tet(t)});
      while (!queue.empty() && !report_.point_limit_reached)
        {
          ++report_.passes;
          next_.clear();
          for (std::size_t i = 0; i < queue.size(); ++i)
            {
              const Candidate &c = queue[i];
              if (mesh_.is_deleted(c.tet) || mesh_.tet(c.tet) != c.vertices || !is_bad(c.tet))
                continue; // gone since it was queued
              switch (refine_tet(c.tet))
                {
                  case Outcome::inserted:
                    if (++report_.inserted % 1000 == 0 && options_.progress)
                      options_.progress(report_.inserted, queue.size() - i + next_.size());
                    break;
                  case Outcome::boundary:
                    ++report_.rejected_boundary;
                    break;
                  case Outcome::spacing:
                    ++report_.rejected_spacing;
                    break;
                }
              if (report_.inserted >= limit)
                {
                  report_.point_limit_reached = true;
                  break;
                }
            }
          queue.swap(next_);
        }
      return report_;
    }
  } // namespace

  RefinementReport
  refine_interior(DomainMesh &domain, const RefinementOptions &options)
  {
    return Refiner(domain, options).run();
  }
} // namespace intact
