#include <intact/relocation/smart_laplacian.h>

namespace intact
{
  std::optional<Point3>
  smart_laplacian(const StarBoundary &star, const Point3 &p, const unsigned int max_halvings)
  {
    if (star.faces.empty())
      return std::nullopt;
    const Point3 target = star_vertex_centroid(star);
    const bool valid_now = is_valid_position(star, p);
    const double quality_now = valid_now ? min_quality(star, p) : 0.0;
    // Of the valid steps, the one with the best worst quality: taking the
    // first valid one left near-flat tets (doc/relocation.md).
    std::optional<Point3> best;
    double best_quality = quality_now;
    double t = 1.0;
    for (unsigned int k = 0; k <= max_halvings; ++k, t *= 0.5)
      {
        const Point3 q{p[0] + t * (target[0] - p[0]), p[1] + t * (target[1] - p[1]),
                       p[2] + t * (target[2] - p[2])};
        // Once a position is in hand, a step whose quality cannot reach
        // it is dropped before the exact orientations.
        const bool must_beat = valid_now || best;
        const double quality = must_beat ? min_quality_down_to(star, q, best_quality) : 0.0;
        if ((must_beat && !(quality >= best_quality)) || !is_valid_position(star, q))
          continue;
        if (!must_beat)
          {
            best = q;
            best_quality = min_quality(star, q);
            continue;
          }
        if (quality >= best_quality)
          {
            best = q;
            best_quality = quality;
          }
      }
    return best;
  }
} // namespace intact
