/**
 * @file
 * intact-bench-relocation: relocations per second, and the quality of the
 * position chosen, for random star-shaped stars of 10 to 60 faces with the
 * point put on a face plane (a flat tet), for each way of choosing the
 * point in the feasible region:
 *
 *   lp_chebyshev     one LP, no region vertices;
 *   lp_barycentre    the paper's choice: LP plus the region's vertices;
 *   lp_best_quality  LP, vertices, and the best of several candidates;
 *   laplacian_lp     smart Laplacian first, LP (best quality) if it fails.
 *
 * One line per (faces, method):
 *   faces=F method=M relocations_per_s=X mean_min_gamma=Q worst_min_gamma=W
 */
#include <intact/relocation/relocate_point.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;

  /// A star-shaped star around the origin with 2n - 4 faces: the hull of n
  /// random directions, each vertex pushed to a random radius.
  intact::StarBoundary
  random_star(unsigned int n_directions, std::mt19937 &g)
  {
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> radius(0.5, 1.5);
    std::vector<K::Point_3> directions;
    while (directions.size() < n_directions)
      {
        const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
        directions.emplace_back(x / l, y / l, z / l);
      }
    CGAL::Surface_mesh<K::Point_3> hull;
    CGAL::convex_hull_3(directions.begin(), directions.end(), hull);
    std::map<CGAL::Surface_mesh<K::Point_3>::Vertex_index, double> r;
    for (const auto v : hull.vertices())
      r[v] = radius(g);
    intact::StarBoundary star;
    for (const auto f : hull.faces())
      {
        intact::Triangle3 t;
        int i = 0;
        for (const auto v : CGAL::vertices_around_face(hull.halfedge(f), hull))
          {
            const auto &p = hull.point(v);
            t[i++] = {p.x() * r[v], p.y() * r[v], p.z() * r[v]};
          }
        // Outward-oriented hull faces: reverse so the origin is on the positive side.
        std::swap(t[1], t[2]);
        star.faces.push_back(t);
      }
    return star;
  }
} // namespace

int
main(int argc, char **argv)
{
  const int n_stars = argc > 1 ? std::atoi(argv[1]) : 2000;
  std::mt19937 g(7);
  intact::FeasibleRegionSolver glpk(intact::FeasibleRegionSolver::Method::glpk);
  intact::FeasibleRegionSolver active_set(intact::FeasibleRegionSolver::Method::active_set);
  for (const unsigned int n_directions : {7u, 12u, 17u, 22u, 32u})
    {
      std::vector<intact::StarBoundary> stars;
      std::vector<intact::Point3> starts;
      while (stars.size() < std::size_t(n_stars))
        {
          // Few random directions may all lie in one hemisphere; keep only
          // stars whose kernel holds the origin, so every star is solvable.
          intact::StarBoundary star = random_star(n_directions, g);
          if (!intact::is_valid_position(star, {0, 0, 0}))
            continue;
          stars.push_back(std::move(star));
          const auto &f = stars.back().faces[0];
          starts.push_back({(f[0][0] + f[1][0] + f[2][0]) / 3, (f[0][1] + f[1][1] + f[2][1]) / 3,
                            (f[0][2] + f[1][2] + f[2][2]) / 3});
        }
      const std::size_t faces = stars[0].faces.size();
      struct Method
      {
        const char *name;
        bool laplacian;
        intact::RegionPoint point;
        intact::FeasibleRegionSolver *solver;
      };
      // The optimisation's solver (chebyshev_ball()) beside GLPK on the same LPs.
      for (const Method m : {Method{"lp_chebyshev", false, intact::RegionPoint::chebyshev_centre, &glpk},
                             Method{"lp_chebyshev_active_set", false, intact::RegionPoint::chebyshev_centre, &active_set},
                             Method{"lp_barycentre", false, intact::RegionPoint::barycentre, &glpk},
                             Method{"lp_best_quality", false, intact::RegionPoint::best_quality, &glpk},
                             Method{"laplacian_lp", true, intact::RegionPoint::best_quality, &glpk}})
        {
          intact::RelocationOptions options;
          options.laplacian_first = m.laplacian;
          options.region_point = m.point;
          double sum = 0, worst = 1;
          int failed = 0;
          const auto start = std::chrono::steady_clock::now();
          for (int i = 0; i < n_stars; ++i)
            {
              const intact::Relocation r = intact::relocate_point(stars[i], starts[i], *m.solver, options);
              if (r.status != intact::Relocation::Status::moved || !intact::is_valid_position(stars[i], r.position))
                ++failed;
              sum += r.min_quality;
              worst = std::min(worst, r.min_quality);
            }
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::printf("faces=%zu method=%s relocations_per_s=%.0f mean_min_gamma=%.4f worst_min_gamma=%.4f failed=%d\n",
                      faces, m.name, n_stars / seconds, sum / n_stars, worst, failed);
          if (failed)
            return 2;
        }
    }
  return 0;
}
