#include <intact/geometry/predicates.h>
#include <intact/relocation/relocate_point.h>
#include <intact/relocation/smart_laplacian.h>

namespace intact
{
  namespace
  {
    Point3
    average(const std::vector<Point3> &points)
    {
      Point3 c{0, 0, 0};
      for (const Point3 &p : points)
        for (int k = 0; k < 3; ++k)
          c[k] += p[k];
      for (int k = 0; k < 3; ++k)
        c[k] /= double(points.size());
      return c;
    }

    Point3
    lerp(const Point3 &a, const Point3 &b, const double t)
    {
      return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
    }

    /// The candidate of the region with the best worst-quality; the
    /// Chebyshev centre (valid by construction) if no other is better.
    Point3
    best_candidate(const StarBoundary &star, const FeasibleRegion &region)
    {
      std::vector<Point3> candidates = {region.chebyshev_centre};
      if (!region.vertices.empty())
        {
          const Point3 barycentre = average(region.vertices);
          candidates.push_back(barycentre);
          candidates.push_back(lerp(region.chebyshev_centre, barycentre, 0.5));
          for (const Point3 &v : region.vertices)
            for (const double t : {0.25, 0.5})
              candidates.push_back(lerp(region.chebyshev_centre, v, t));
        }
      Point3 best = region.chebyshev_centre;
      double best_quality = min_quality(star, best);
      for (const Point3 &c : candidates)
        if (const double q = min_quality(star, c); q > best_quality && is_valid_position(star, c))
          {
            best = c;
            best_quality = q;
          }
      return best;
    }

    Relocation
    from_region(const FeasibleRegion &region)
    {
      Relocation r;
      r.inradius = region.inradius;
      r.reason = region.reason;
      r.status = region.status == FeasibleRegion::Status::degenerate ? Relocation::Status::degenerate
                                                                     : Relocation::Status::locked;
      return r;
    }
  } // namespace

  Relocation
  relocate_point(const StarBoundary &star, const Point3 &p, FeasibleRegionSolver &solver,
                 const RelocationOptions &options)
  {
    if (options.laplacian_first)
      if (const auto q = smart_laplacian(star, p))
        {
          Relocation r;
          r.status = Relocation::Status::moved;
          r.method = Relocation::Method::laplacian;
          r.position = *q;
          r.min_quality = min_quality(star, *q);
          return r;
        }
    const bool vertices = options.region_point != RegionPoint::chebyshev_centre;
    const FeasibleRegion region = solver.solve(star, vertices);
    if (region.status != FeasibleRegion::Status::interior)
      return from_region(region);
    Point3 target = region.chebyshev_centre;
    if (options.region_point == RegionPoint::barycentre && !region.vertices.empty())
      {
        // The paper's choice; fall back to the centre if rounding puts it on a face.
        const Point3 barycentre = average(region.vertices);
        if (is_valid_position(star, barycentre))
          target = barycentre;
      }
    else if (options.region_point == RegionPoint::best_quality)
      target = best_candidate(star, region);
    Relocation r;
    r.status = Relocation::Status::moved;
    r.method = Relocation::Method::linear_programming;
    r.position = target;
    r.min_quality = min_quality(star, target);
    r.inradius = region.inradius;
    return r;
  }

  Relocation
  relocate_in_polygon(const std::vector<Point3> &polygon, FeasibleRegionSolver &solver,
                      const RegionPoint region_point)
  {
    const FeasibleRegion region = solver.solve_polygon(polygon, region_point != RegionPoint::chebyshev_centre);
    if (region.status != FeasibleRegion::Status::interior)
      return from_region(region);
    Point3 target = region.chebyshev_centre;
    if (region_point != RegionPoint::chebyshev_centre && !region.vertices.empty())
      {
        const Point3 barycentre = average(region.vertices);
        bool valid = true;
        for (std::size_t i = 0; i < polygon.size() && valid; ++i)
          valid = orient2d(polygon[i], polygon[(i + 1) % polygon.size()], barycentre) > 0;
        if (valid)
          target = barycentre;
      }
    Relocation r;
    r.status = Relocation::Status::moved;
    r.method = Relocation::Method::linear_programming;
    r.position = target;
    r.inradius = region.inradius;
    return r;
  }
} // namespace intact
