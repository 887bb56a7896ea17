/**
 * @file
 * intact-bench-delaunay: Delaunay tetrahedralization of N uniform random
 * points with intact and with CGAL's Delaunay_triangulation_3 (range
 * insert, Epick) in the same process.
 *
 * The runs alternate (intact, CGAL, intact, ...) so that both see the same
 * machine state, and each side keeps its best of three.  The last line is
 * machine-readable:
 *
 *   points=N intact_pps=X cgal_pps=Y ratio=X/Y bytes_per_tet=B
 *
 * pps is points per second; bytes_per_tet is the memory held by intact's
 * tet arrays (by capacity) divided by the number of real tets.
 */
#include <intact/delaunay/delaunay_tetrahedralize.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Cgal_dt = CGAL::Delaunay_triangulation_3<Kernel>;

  struct Arguments
  {
    std::size_t points = 1000000;
    unsigned long seed = 1;
    int runs = 3;
  };

  [[noreturn]] void
  usage(const char *why)
  {
    std::fprintf(stderr, "intact-bench-delaunay: %s\nusage: intact-bench-delaunay --points N [--seed S] [--runs R]\n",
                 why);
    std::exit(1);
  }

  Arguments
  parse(int argc, char **argv)
  {
    Arguments a;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
          usage(("missing value after " + arg).c_str());
        char *end = nullptr;
        const unsigned long value = std::strtoul(argv[++i], &end, 10);
        if (*end != '\0' || value == 0)
          usage(("not a positive integer: " + std::string(argv[i])).c_str());
        if (arg == "--points")
          a.points = value;
        else if (arg == "--seed")
          a.seed = value;
        else if (arg == "--runs")
          a.runs = static_cast<int>(value);
        else
          usage(("unknown option " + arg).c_str());
      }
    return a;
  }

  double
  seconds_since(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
} // namespace

int
main(int argc, char **argv)
{
  const Arguments args = parse(argc, argv);
  std::mt19937_64 generator(args.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<intact::Point3> points(args.points);
  for (auto &p : points)
    p = {uniform(generator), uniform(generator), uniform(generator)};
  std::vector<Kernel::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto &p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);

  double best_intact = 1e300, best_cgal = 1e300;
  std::size_t intact_tets = 0, cgal_tets = 0, bytes = 0;
  for (int run = 0; run < args.runs; ++run)
    {
      {
        const auto start = std::chrono::steady_clock::now();
        intact::DelaunayResult r = intact::delaunay_tetrahedralize(points);
        const double t = seconds_since(start);
        best_intact = std::min(best_intact, t);
        intact_tets = r.mesh.n_real_tets();
        bytes = r.mesh.tet_array_bytes();
        std::fprintf(stderr, "run %d: intact %.3f s, %zu tets\n", run, t, intact_tets);
      }
      {
        const auto start = std::chrono::steady_clock::now();
        Cgal_dt dt(cgal_points.begin(), cgal_points.end());
        const double t = seconds_since(start);
        best_cgal = std::min(best_cgal, t);
        cgal_tets = dt.number_of_finite_cells();
        std::fprintf(stderr, "run %d: cgal   %.3f s, %zu tets\n", run, t, cgal_tets);
      }
    }
  if (intact_tets != cgal_tets)
    std::fprintf(stderr, "warning: tet counts differ (intact %zu, cgal %zu)\n", intact_tets, cgal_tets);
  const double intact_pps = double(args.points) / best_intact;
  const double cgal_pps = double(args.points) / best_cgal;
  std::printf("points=%zu intact_pps=%.0f cgal_pps=%.0f ratio=%.3f bytes_per_tet=%.2f\n", args.points, intact_pps,
              cgal_pps, intact_pps / cgal_pps, double(bytes) / double(intact_tets));
  return intact_tets == cgal_tets ? 0 : 2;
}
