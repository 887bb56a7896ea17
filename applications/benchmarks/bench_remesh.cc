// intact-bench-remesh: what a remeshing step costs as the mesh grows around
// a cavity of fixed size (issue 7).  The channel of the FSI demo is scaled
// by k in every direction at the same element size, so the mesh has about
// k^3 times the tets while the body, its motion and so its cavities stay
// the same.  Each scale runs the same steps of the demo's motion and
// prints the median time of MovingMesh::move() per step, against meshing
// the whole moved domain again (intact: recovery + refinement; and TetGen
// -pYQ, recovery only, when the program is there) in the same run.
//
// usage: intact-bench-remesh [--size H] [--steps N] [--scales 1,2,4] [--tetgen PATH]
//                            [--layers L] [--rounds R]   (RemeshOptions::cavity_layers, optimisation rounds)
#include "../fsi_moving_interface/channel_with_body.h"

#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>
#include <intact/remesh/moving_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  intact::VolumeMesh
  mesh_domain(const intact::SurfaceMesh &surface, const intact::Point3 &hole, const double size, double &recovery_s)
  {
    intact::RecoveryOptions recovery;
    recovery.holes = {hole};
    const auto start = Clock::now();
    intact::BoundaryRecovery r = intact::recover_boundary(surface, recovery);
    recovery_s = seconds_since(start);
    if (!r.report.success)
      throw std::runtime_error("recovery failed: " + r.report.failures.front());
    intact::MeshRefinementOptions refinement;
    refinement.refinement.size = size;
    intact::refine_mesh(surface, r.mesh, refinement);
    return r.mesh;
  }

  /// TetGen -pYQ on the surface with its hole, wall seconds; negative if it failed.
  double
  run_tetgen(const std::string &tetgen, const intact::SurfaceMesh &s, const intact::Point3 &hole)
  {
    const std::string file = "/tmp/intact-bench-remesh.smesh";
    {
      std::ofstream out(file);
      out << std::setprecision(17) << s.points.size() << " 3 0 0\n";
      for (std::size_t i = 0; i < s.points.size(); ++i)
        out << i << " " << s.points[i][0] << " " << s.points[i][1] << " " << s.points[i][2] << "\n";
      out << s.triangles.size() << " 0\n";
      for (const auto &t : s.triangles)
        out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      out << "1\n0 " << hole[0] << " " << hole[1] << " " << hole[2] << "\n0\n";
    }
    const auto start = Clock::now();
    const int rc = std::system((tetgen + " -pYQ " + file + " > /dev/null 2>&1").c_str());
    const double t = seconds_since(start);
    return rc == 0 ? t : -1;
  }

  intact::Point3
  centroid(const std::vector<intact::Point3> &p)
  {
    intact::Point3 c{0, 0, 0};
    for (const auto &x : p)
      for (int d = 0; d < 3; ++d)
        c[d] += x[d] / p.size();
    return c;
  }
} // namespace

int
main(int argc, char **argv)
{
  double size = 0.2;
  unsigned int steps = 10;
  std::vector<double> scales = {1, 2, 4};
  std::string tetgen = "tetgen";
  intact::RemeshOptions defaults;
  unsigned int layers = defaults.cavity_layers, rounds = defaults.refinement.optimization.rounds;
  for (int i = 1; i + 1 < argc; i += 2)
    {
      const std::string a = argv[i], v = argv[i + 1];
      if (a == "--size")
        size = std::stod(v);
      else if (a == "--steps")
        steps = std::stoul(v);
      else if (a == "--tetgen")
        tetgen = v;
      else if (a == "--layers")
        layers = std::stoul(v);
      else if (a == "--rounds")
        rounds = std::stoul(v);
      else if (a == "--scales")
        {
          scales.clear();
          std::stringstream ss(v);
          for (std::string x; std::getline(ss, x, ',');)
            scales.push_back(std::stod(x));
        }
      else
        {
          std::cerr << "usage: intact-bench-remesh [--size H] [--steps N] [--scales 1,2,4] [--tetgen PATH] [--layers L] "
                       "[--rounds R]\n";
          return 1;
        }
    }
  const bool have_tetgen = std::system(("command -v " + tetgen + " > /dev/null 2>&1").c_str()) == 0;
  std::cout << "scale  tets      step_median_s  step_max_s  cavity_tets  us_per_cavity_tet  whole_intact_s  "
               "whole/step  recovery_intact_s  recovery_tetgen_pYQ_s  worst_dihedral\n";
  std::vector<double> medians, per_tet;
  for (const double k : scales)
    {
      fsi::ChannelWithBody g = fsi::make_channel_with_body(4 * k, k, k, 2 * size, 3);
      g.body_centre = {1.5, 0.5 * k, 0.5 * k};
      double ignored = 0;
      intact::MovingMesh moving(mesh_domain(g.surface, centroid(g.body_reference), size, ignored), g.surface);
      const std::size_t tets = moving.n_tets();
      intact::RemeshOptions options;
      options.refinement.refinement.size = size;
      options.cavity_layers = layers;
      options.refinement.optimization.rounds = rounds;
      std::vector<double> times;
      double cavity = 0, total = 0, worst = 180;
      for (unsigned int step = 1; step <= steps; ++step)
        {
          const intact::RemeshReport r = moving.move(g.body_vertices, fsi::body_positions(g, step), options);
          if (r.status == intact::RemeshStatus::failed)
            {
              std::cerr << "scale " << k << " step " << step << " failed: " << r.reason << "\n";
              return 3;
            }
          times.push_back(r.seconds);
          worst = std::min(worst, r.worst_dihedral);
          total += r.seconds;
          if (std::getenv("INTACT_BENCH_VERBOSE"))
            std::cerr << "  scale " << k << " step " << step << ": " << r.seconds << " s (find " << r.seconds_relax_and_find
                      << ", cavities " << r.seconds_cavities << ", optimise " << r.seconds_optimize << "), cavity "
                      << r.cavity_tets << ", growth " << r.growth_steps << "\n";
          cavity += r.cavity_tets;
        }
      std::vector<double> sorted = times;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted[sorted.size() / 2];
      medians.push_back(median);
      // The whole moved domain meshed again, as a solver without local
      // remeshing would have to.
      const intact::Point3 hole = centroid(fsi::body_positions(g, steps));
      const auto start = Clock::now();
      double recovery = 0;
      mesh_domain(moving.surface(), hole, size, recovery);
      const double whole = seconds_since(start);
      per_tet.push_back(1e6 * total / std::max(1.0, cavity));
      const double tg = have_tetgen ? run_tetgen(tetgen, moving.surface(), hole) : -1;
      std::cout << std::setw(5) << k << "  " << std::setw(8) << tets << "  " << std::setw(13) << median << "  "
                << std::setw(10) << sorted.back() << "  " << std::setw(11) << cavity / steps << "  " << std::setw(17)
                << per_tet.back() << "  " << std::setw(14) << whole << "  " << std::setw(10) << whole / median << "  "
                << std::setw(17) << recovery << "  " << std::setw(21) << tg << "  " << std::setw(13) << worst << std::endl;
    }
  for (std::size_t i = 1; i < medians.size(); ++i)
    std::cout << "scale " << scales[i] << " / scale " << scales[0] << ": median step time ratio "
              << medians[i] / medians[0] << ", time per cavity tet ratio " << per_tet[i] / per_tet[0] << "\n";
  return 0;
}
