// intact-mesh: the volume inside closed triangle surfaces, every input
// triangle kept as a face and no Steiner point left on the boundary.
//
// Exit codes: 0 success, 1 usage or I/O error, 2 invalid input, 3 the
// boundary recovery could not finish (nothing is written then).

#include <intact/base/json.h>
#include <intact/io/input_error.h>
#include <intact/io/read_surface.h>
#include <intact/io/write_atomically.h>
#include <intact/io/write_msh.h>
#include <intact/io/write_quality_plot.h>
#include <intact/mesh_surface.h>

#include "common/output_paths.h"
#include "common/tune_allocator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

namespace
{
  const char *usage = R"(usage: intact-mesh INPUT -o OUTPUT [options]

Tetrahedralizes the volume bounded by the closed triangle surface(s) in
INPUT.  Every input triangle is a face of the result, every boundary face
is an input triangle, and no vertex other than an input vertex lies on the
boundary (the method of Boundary Recovery for 3D Delaunay Triangulation).

  INPUT                 surface mesh: .off (OFF, COFF, NOFF), .obj, .stl, .ply,
                        .mesh (MEDIT: triangle references become tags),
                        .msh (Gmsh 2.2 or 4.1: physical surfaces become tags),
                        .smesh and .poly (TetGen: facets with holes,
                        segments and points; hole and region points used)
  -o, --output FILE     volume mesh: .msh (Gmsh 4.1), .mesh (MEDIT) or
                        .vtu (VTK, with region and quality per cell);
                        written only on success, atomically
  --interface-elements  in .msh output, also write the triangles between two
                        regions (interfaces) as elements of their input's
                        physical surface, for Gmsh, FEniCS and meshio;
                        deal.II's GridIn refuses such files (a boundary id
                        on an internal face), so they are off by default
  --stats FILE          the run report (the paper's Table 2) as JSON, with
                        the intact version, the input and the options;
                        written on failure too (exit codes 2 and 3)
  --steiner-order ORDER paper (default) or random: the order in which
                        Steiner points leave the boundary
  --seed N              seed of the random order (default 1)
  --planar-patches WHEN when-needed (default), always or never: recover
                        missing triangles of a plane by re-meshing the tets
                        that cross them instead of Steiner points in the
                        plane; when-needed runs again with them only if
                        the recovery without them cannot finish
  --deep-flips WHEN     when-needed (default), always or never: flips that
                        first remove the edges blocking a flip, a few levels
                        deep, taken back when they fail; when-needed runs
                        again with them only if the runs without fail
  --plane-flips on|off  on (default): in the run with planar patches, an
                        edge inside a plane of the surface is recovered by
                        flips in that plane, each made possible by at most
                        one new interior point per side, before any Steiner
                        point goes into the plane
  --volume-points on|off
                        on (default): an edge flips leave missing is tried
                        with one interior Steiner point near it, then flips,
                        before points go on the edge
  --segment-point-removal on|off
                        on (default): the points put on edges are removed
                        again by flips where they can be, before the
                        triangles are recovered; off: the paper's Step 4
  --flip-eligibility on|off
                        on (default): a flip recovering an edge may not make
                        a face that the edge passes through (TetGen's rule);
                        off: the paper's flips
  --hole X,Y,Z          a point inside a cell to leave empty (repeatable)
  --region X,Y,Z,ID     the region holding the point gets id ID (>= 1) as its
                        physical volume / material id; regions not named
                        follow the largest ID (repeatable)
  --retries N           if Steiner points are left, suppress again with N
                        seeded random orders (default 3; 0 = never)
  --refine              add interior points (Delaunay refinement) and
                        optimise (flips, smoothing); the boundary is kept
  --quality R           with --refine: radius-edge bound (default 1.5)
  --min-dihedral D      with --refine: a tet whose smallest dihedral angle is below D
                        degrees is refined too (default 10; 0 turns it off)
  --size H              with --refine: target edge length (default: graded
                        from the boundary edges)
  --max-points N        with --refine: refuse a --size that asks for more
                        than about N points, 1.5 V / H^3 for a domain of
                        volume V (default 20000000, about 10 GB; 0: no limit)
  --extra-rounds N      with --refine: up to N optimisation rounds past the
                        three regular ones (default 4), each only while the one before
                        raised the worst dihedral angle, on the tets below
                        three times it; 0 saves a little time
  --raise-worst on|off  with --refine: off (default); on: when no tet is left
                        below 20 degrees, optimise again with the bound 5
                        degrees above the worst angle, while that raises it
                        without lowering the mean gamma (slower)
  --plot FILE.svg|.png  draw the dihedral-angle distribution, as SVG or PNG
  --threads N           threads for the checks of the input and of the
                        result and for the quality figures (default 2, or 1
                        on a machine of one core); the mesh is the same
                        for any N
  -q, --quiet           no progress and no summary
  -h, --help            this text
  --version             the version of intact

Tags: each input triangle keeps its tag (a Gmsh physical surface with its
number and name, an OBJ group, a MEDIT reference, a .poly/.smesh boundary
marker); triangles the input does not tag (OFF, PLY, STL, Gmsh surfaces in
no physical group) carry tag 0.  A Gmsh physical volume numbers and names
the region it fills.  In .msh output a positive tag is the physical
surface of that number (deal.II's boundary id), tag 0 lies in no physical
group (deal.II's default boundary id 0), and each region is the physical
volume of its id (deal.II's material id).  A Gmsh surface in several
physical surfaces takes the smallest.  With --interface-elements an
interface triangle keeps the tag of its input triangle.  MEDIT output
gives each triangle its tag as reference and each tet its region.

Input and outputs: a .msh input must start with $MeshFormat or $NOD (it
is never read as a Gmsh script); input lines are read up to 1 MiB each;
coordinates must lie within +-1e50 and the model be at least 1e-50
across.  A vertex on no triangle is dropped with a warning if it lies
outside the surface.  The output paths must differ from the input and
from each other; each is checked to be writable before any work starts.

Exit codes: 0 success, 1 usage or I/O error, 2 invalid input,
3 the recovery could not finish.
)";

  struct Arguments
  {
    std::string input, output, stats, plot;
    intact::RecoveryOptions options;
    intact::MshOptions msh;
    bool refine = false;
    intact::MeshRefinementOptions refinement;
    bool quiet = false;
    std::size_t max_points = intact::MeshOptions{}.max_points;
    /// 0: two, or one on a machine of one core.
    unsigned int threads = 0;
  };

  double
  parse_number(const std::string &option, const std::string &text)
  {
    std::size_t used = 0;
    double x = 0;
    try
      {
        x = std::stod(text, &used);
      }
    catch (const std::exception &)
      {
        used = 0;
      }
    if (used == 0 || used != text.size())
      throw std::invalid_argument(option + " takes a number, not '" + text + "'");
    return x;
  }

  /// when-needed, always or never, for the options of that form.
  template <typename When>
  When
  parse_when(const std::string &option, const std::string &v)
  {
    if (v != "when-needed" && v != "always" && v != "never")
      throw std::invalid_argument(option + " takes when-needed, always or never, not '" + v + "'");
    return v == "always" ? When::always : v == "never" ? When::never : When::when_needed;
  }

  /// on or off, for the options of that form.
  bool
  parse_on_off(const std::string &option, const std::string &v)
  {
    if (v != "on" && v != "off")
      throw std::invalid_argument(option + " takes on or off, not '" + v + "'");
    return v == "on";
  }

  /// A whole number from @p low to @p high, for the options that take one.
  unsigned long
  parse_whole(const std::string &option, const std::string &text, const unsigned long low, const unsigned long high)
  {
    const double n = parse_number(option, text);
    if (!(n >= double(low) && n <= double(high) && n == std::floor(n)))
      throw std::invalid_argument(option + " takes a whole number from " + std::to_string(low) + " to " +
                                  std::to_string(high) + ", not '" + text + "'");
    return static_cast<unsigned long>(n);
  }

  bool
  parse(int argc, char **argv, Arguments &a, std::string &error)
  {
    std::vector<std::string> refinement_only;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
          if (i + 1 >= argc)
            throw std::invalid_argument(arg + " needs a value");
          return argv[++i];
        };
        if (arg == "--quality" || arg == "--min-dihedral" || arg == "--size" || arg == "--extra-rounds" ||
            arg == "--raise-worst" || arg == "--max-points")
          refinement_only.push_back(arg);
        try
          {
            if (arg == "-h" || arg == "--help")
              {
                std::cout << usage;
                std::exit(0);
              }
            else if (arg == "--version")
              {
                std::cout << "intact-mesh " << intact::version() << "\n";
                std::exit(0);
              }
            else if (arg == "-o" || arg == "--output")
              a.output = value();
            else if (arg == "--stats")
              a.stats = value();
            else if (arg == "--steiner-order")
              {
                const std::string v = value();
                if (v != "paper" && v != "random")
                  throw std::invalid_argument("--steiner-order takes paper or random, not '" + v + "'");
                a.options.steiner_order = v == "paper" ? intact::SteinerOrder::paper : intact::SteinerOrder::random;
              }
            else if (arg == "--planar-patches")
              a.options.planar_patches = parse_when<intact::PlanarPatches>(arg, value());
            else if (arg == "--deep-flips")
              a.options.deep_flips = parse_when<intact::DeepFlips>(arg, value());
            else if (arg == "--plane-flips")
              a.options.plane_flips = parse_on_off(arg, value());
            else if (arg == "--volume-points")
              a.options.volume_points = parse_on_off(arg, value());
            else if (arg == "--segment-point-removal")
              a.options.segment_point_removal = parse_on_off(arg, value());
            else if (arg == "--flip-eligibility")
              a.options.flip_eligibility = parse_on_off(arg, value());
            else if (arg == "--hole")
              {
                const std::string v = value();
                intact::Point3 p;
                char c1 = 0, c2 = 0;
                std::istringstream in(v);
                if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !in.eof())
                  throw std::invalid_argument("--hole takes X,Y,Z, not '" + v + "'");
                a.options.holes.push_back(p);
              }
            else if (arg == "--region")
              {
                const std::string v = value();
                intact::RegionMarker r;
                char c1 = 0, c2 = 0, c3 = 0;
                std::istringstream in(v);
                if (!(in >> r.point[0] >> c1 >> r.point[1] >> c2 >> r.point[2] >> c3 >> r.id) || c1 != ',' ||
                    c2 != ',' || c3 != ',' || !in.eof() || r.id < 1)
                  throw std::invalid_argument("--region takes X,Y,Z,ID with a whole ID from 1, not '" + v + "'");
                a.options.regions.push_back(r);
              }
            else if (arg == "--retries")
              a.options.suppression_retries = static_cast<unsigned int>(parse_whole(arg, value(), 0, 1000));
            else if (arg == "--threads")
              a.threads = static_cast<unsigned int>(parse_whole(arg, value(), 1, 1024));
            else if (arg == "--seed")
              a.options.random_seed = static_cast<std::uint32_t>(parse_whole(arg, value(), 0, 4294967295ul));
            else if (arg == "--refine")
              a.refine = true;
            else if (arg == "--quality")
              {
                a.refinement.refinement.radius_edge_bound = parse_number(arg, value());
                if (!(a.refinement.refinement.radius_edge_bound >= 1.0))
                  throw std::invalid_argument("--quality must be at least 1 (a radius-edge bound)");
              }
            else if (arg == "--min-dihedral")
              {
                a.refinement.refinement.sliver_bound = parse_number(arg, value());
                if (!(a.refinement.refinement.sliver_bound >= 0.0 && a.refinement.refinement.sliver_bound < 60.0))
                  throw std::invalid_argument("--min-dihedral takes an angle in degrees from 0 to below 60");
              }
            else if (arg == "--size")
              {
                a.refinement.refinement.size = parse_number(arg, value());
                if (!(a.refinement.refinement.size > 0) || !std::isfinite(a.refinement.refinement.size))
                  throw std::invalid_argument("--size must be a positive length");
              }
            else if (arg == "--extra-rounds")
              a.refinement.optimization.extra_rounds = static_cast<unsigned int>(parse_whole(arg, value(), 0, 100));
            else if (arg == "--max-points")
              a.max_points = parse_whole(arg, value(), 0, 4000000000ul);
            else if (arg == "--raise-worst")
              a.refinement.optimization.raise_step = parse_on_off(arg, value()) ? 5.0 : 0.0;
            else if (arg == "--interface-elements")
              a.msh.interface_elements = true;
            else if (arg == "--plot")
              a.plot = value();
            else if (arg == "-q" || arg == "--quiet")
              a.quiet = true;
            else if (!arg.empty() && arg[0] == '-')
              throw std::invalid_argument("unknown option " + arg);
            else if (a.input.empty())
              a.input = arg;
            else
              throw std::invalid_argument("more than one input: '" + a.input + "' and '" + arg + "'");
          }
        catch (const std::exception &e)
          {
            error = e.what();
            return false;
          }
      }
    auto ends_with = [](const std::string &s, const std::string &e) {
      return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
    };
    if (a.input.empty() || a.output.empty())
      error = a.input.empty() ? "no input file" : "no output file (-o)";
    else if (!ends_with(a.output, ".msh") && !ends_with(a.output, ".mesh") && !ends_with(a.output, ".vtu"))
      error = "unknown output format '" + a.output + "': use .msh (Gmsh 4.1), .mesh (MEDIT) or .vtu (VTK)";
    else if (!a.plot.empty() && !ends_with(a.plot, ".svg") && !ends_with(a.plot, ".png"))
      error = "--plot writes SVG or PNG by the extension: name a file ending in .svg or .png, not '" + a.plot + "'";
    else if (!a.refine && !refinement_only.empty())
      error = refinement_only.front() + " has no effect without --refine";
    else
      error = intact::tools::check_output_paths(a.input, {{"-o", a.output}, {"--stats", a.stats}, {"--plot", a.plot}});
    return error.empty();
  }

  void
  print_summary(const intact::RecoveryReport &r)
  {
    std::fprintf(stderr,
                 "intact-mesh: %s\n"
                 "  input              %zu vertices, %zu triangles\n"
                 "  missing            edges %zu -> %zu after flips -> %zu after %zu volume points,\n"
                 "                     faces %zu -> %zu after flips -> %zu\n"
                 "  Steiner points     %zu on edges (max %zu per edge), %zu on faces (max %zu per face)\n"
                 "  suppression        %zu iterations, %zu locked, relocated %zu by Laplacian, %zu by LP\n"
                 "  locked points      %zu face swaps, %zu collapsed onto a neighbour, %zu attempt(s)\n"
                 "  boundary Steiner   %zu remaining\n"
                 "  output             %zu tets, %zu points (%zu interior), %zu regions\n"
                 "  time               %.3f s\n",
                 r.success ? "boundary recovered" : "FAILED", r.input_vertices, r.input_triangles,
                 r.missing_edges_after_delaunay, r.missing_edges_after_flips, r.missing_edges_after_volume_points,
                 r.volume_points, r.missing_faces_after_delaunay, r.missing_faces_after_flips,
                 r.missing_faces_after_volume_points, r.steiner_points_on_edges, r.max_steiner_per_edge,
                 r.steiner_points_on_faces, r.max_steiner_per_face, r.suppression_iterations, r.locked_points,
                 r.relocations_laplacian, r.relocations_lp, r.face_swaps, r.collapsed_points, r.suppression_attempts,
                 r.boundary_steiner_points_remaining, r.tets, r.points,
                 r.interior_points, r.regions, r.seconds.count("total") ? r.seconds.at("total") : 0.0);
  }
  /// The summary of a run: the paper's Table 2, the quality and the refinement.
  void
  print_run(const intact::MeshResult &result, const Arguments &args)
  {
    print_summary(result.report.recovery);
    if (result.status != intact::MeshStatus::success)
      return;
    const intact::QualityStatistics &quality = result.report.quality;
    std::fprintf(stderr,
                 "  quality            dihedral min %.3g deg (mean of tet minima %.3g), gamma min %.3g avg %.3g\n",
                 quality.dihedral_min, quality.dihedral_min_avg, quality.gamma_min, quality.gamma_avg);
    if (!args.refine)
      return;
    const intact::MeshRefinementReport &refinement = result.report.refinement;
    std::fprintf(stderr,
                 "  refinement         %zu points inserted (%.3f s); optimisation %zu flips, %zu points, "
                 "%zu vertices smoothed (%.3f s)\n",
                 refinement.refinement.inserted, refinement.seconds_refinement,
                 refinement.optimization.edge_removals + refinement.optimization.flips_23,
                 refinement.optimization.inserted, refinement.optimization.smoothed, refinement.seconds_optimization);
    const double target = args.refinement.refinement.sliver_bound;
    if (result.report.tets_below_dihedral_target > 0)
      std::fprintf(stderr, "  below target       %zu tets have a dihedral angle below --min-dihedral %g (worst %.3g)\n",
                   result.report.tets_below_dihedral_target, target, quality.dihedral_min);
    else if (target > 0)
      std::fprintf(stderr, "  target             every tet's dihedral angles at least --min-dihedral %g\n", target);
  }

  /// The report's JSON with the tool's own fields (the input, the
  /// arguments) after the first brace.
  std::string
  report_json(const intact::MeshResult &r, const Arguments &a, int argc, char **argv)
  {
    std::string command;
    for (int i = 1; i < argc; ++i)
      command.append(i > 1 ? ", " : "").append(intact::json_string(argv[i]));
    std::string json = r.report.to_json(r.status);
    std::string problems;
    for (std::size_t i = 0; i < r.problems.size(); ++i)
      problems.append(i ? ",\n    " : "\n    ").append(intact::json_string(r.problems[i].message));
    json.insert(json.find('{') + 1, "\n  \"input\": " + intact::json_string(a.input) + ",\n  \"arguments\": [" + command +
                                      "],\n  \"problems\": [" + problems + (problems.empty() ? "]," : "\n  ],"));
    return json;
  }

  /// The report of a run whose input file could not be read as a surface.
  intact::MeshResult
  refused(const std::string &why)
  {
    intact::MeshResult r;
    r.problems.push_back({intact::SurfaceProblem::Kind::file_format, why});
    r.n_problems = 1;
    return r;
  }

  /// Writes the report, if asked for; a failure to write it is said, not fatal here.
  bool
  write_stats(const Arguments &a, const intact::MeshResult &r, int argc, char **argv)
  {
    if (a.stats.empty())
      return true;
    try
      {
        intact::write_atomically(a.stats, [&](std::ostream &o) { o << report_json(r, a, argc, argv); });
        return true;
      }
    catch (const std::exception &e)
      {
        std::cerr << "intact-mesh: " << e.what() << "\n";
        return false;
      }
  }

  /// Prints the problems of a failed run (capped lists with their counts).
  void
  print_problems(const intact::MeshResult &r, const std::string &input)
  {
    if (r.status == intact::MeshStatus::invalid_input)
      std::cerr << "\nintact-mesh: invalid input '" << input << "': " << r.n_problems << " problem(s)\n";
    for (const intact::SurfaceProblem &p : r.problems)
      std::cerr << "  " << p.message << "\n";
    if (r.n_problems > r.problems.size())
      std::cerr << "  ... and " << r.n_problems - r.problems.size() << " more\n";
    std::cerr << "intact-mesh: no output written\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  intact::tools::keep_freed_memory();
  Arguments args;
  std::string error;
  if (!parse(argc, argv, args, error))
    {
      std::cerr << "intact-mesh: " << error << "\nsee intact-mesh --help\n";
      return 1;
    }
  intact::tools::clean_up_on_signals();
  intact::MeshOptions options;
  options.recovery = args.options;
  options.refine = args.refine;
  options.refinement = args.refinement;
  options.max_points = args.max_points;
  // Two: the tool's parallel work is two-way (its checks beside the recovery).
  options.threads = args.threads > 0 ? args.threads : std::thread::hardware_concurrency() > 1 ? 2 : 1;
  // Measured here instead, on the second core while the mesh is written.
  options.measure_quality = false;
  const bool show_progress = !args.quiet && ::isatty(STDERR_FILENO);
  if (show_progress)
    options.progress = [last = std::string(), shown = -1](const std::string &phase, double fraction) mutable {
      const int percent = static_cast<int>(100 * fraction);
      if (percent != shown || phase != last)
        std::fprintf(stderr, "\r%-20s %3d%%", phase.c_str(), percent);
      last = phase, shown = percent;
    };
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](const Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const Clock::time_point start = Clock::now();
  intact::SurfaceMesh surface;
  try
    {
      surface = intact::read_surface(args.input);
    }
  catch (const intact::FileAccessError &e)
    {
      std::cerr << "intact-mesh: " << e.what() << "\nintact-mesh: no output written\n";
      return 1;
    }
  catch (const intact::InputError &e)
    {
      std::cerr << "intact-mesh: invalid input: " << e.what() << "\nintact-mesh: no output written\n";
      write_stats(args, refused(e.what()), argc, argv);
      return 2;
    }
  const double reading = seconds_since(start);
  intact::MeshResult result = intact::mesh_surface(surface, options);
  if (show_progress)
    std::fprintf(stderr, "\r%-60s\r", "");
  if (!args.quiet)
    for (const intact::SurfaceProblem &w : result.warnings)
      std::cerr << "intact-mesh: warning: " << w.message << "\n";
  if (result.status == intact::MeshStatus::invalid_input)
    {
      print_problems(result, args.input);
      write_stats(args, result, argc, argv);
      return 2;
    }
  const bool success = result.status == intact::MeshStatus::success;
  // The quality is for the summary, the report and the plot only.  It is
  // measured on the second core while the mesh is written.
  const bool need_quality = success && (!args.quiet || !args.stats.empty() || !args.plot.empty());
  std::future<intact::QualityStatistics> measured;
  if (need_quality)
    measured = std::async(options.threads > 1 ? std::launch::async : std::launch::deferred,
                          [&mesh = result.mesh] { return intact::measure_quality(mesh.points, mesh.tets); });
  try
    {
      if (success)
        intact::write_volume_mesh(args.output, result.mesh, result.surface, args.msh);
      if (need_quality)
        {
          result.report.quality = measured.get();
          result.report.quality_measured = true;
        }
      // The tool's phases around the library's: its total is the whole
      // run, the mesh file written.
      auto &seconds = result.report.recovery.seconds;
      seconds["reading"] = reading;
      seconds["total"] = seconds_since(start);
      if (!args.stats.empty())
        intact::write_atomically(args.stats, [&](std::ostream &o) { o << report_json(result, args, argc, argv); });
      if (success && !args.plot.empty())
        intact::write_quality_plot(args.plot, result.report.quality, args.input);
    }
  catch (const std::exception &e)
    {
      std::cerr << "intact-mesh: " << e.what() << "\n";
      if (success)
        {
          std::remove(args.output.c_str()); // all outputs or none
          std::cerr << "intact-mesh: no output written\n";
        }
      return 1;
    }
  if (!args.quiet)
    print_run(result, args);
  if (!success)
    {
      print_problems(result, args.input);
      return 3;
    }
  return 0;
}
