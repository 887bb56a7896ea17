/**
 * fsi-moving-interface: the time loop intact is built for, written like a
 * deal.II tutorial step.
 *
 * A body moves fast through a channel (translation, rotation, stretch: more
 * than an element per step, so a fixed mesh would tangle within a few
 * steps).  Each step
 *
 *  1. moves the body's surface vertices to their prescribed positions,
 *  2. remeshes the fluid locally around it (intact::MovingMesh: the
 *     interface triangles stay exact, no Steiner point lands on them),
 *  3. checks, independently of the remesher, that every interface triangle
 *     is a face of the fluid mesh with exactly the prescribed coordinates,
 *     that every tet is positive under exact predicates and that the tets
 *     fill exactly the fluid's volume,
 *  4. carries the temperature field from the old mesh to the new one
 *     (intact::transfer_field, intact's own point location),
 *  5. solves one backward Euler step of the heat equation in the fluid with
 *     FE_SimplexP, MappingFE and Trilinos AMG: the body is hot (u = 1), the
 *     inlet and outlet are cold (u = 0), the walls are insulated,
 *  6. writes VTU files and a PVD record for ParaView.
 *
 * Exit codes: 0 every step passed, 1 usage or I/O error, 3 a step failed
 * (remeshing, a check, or the solver), with the reason on stderr.
 */
#include "channel_with_body.h"

#include <intact/base/exceptions.h>
#include <intact/dealii/transfer_field.h>
#include <intact/dealii/triangulation_from_mesh.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/io/write_atomically.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>
#include <intact/remesh/moving_mesh.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

using namespace dealii;

namespace
{
  struct Options
  {
    unsigned int steps = 120;
    unsigned int degree = 1;
    unsigned int every = 10; // VTU output every so many steps (0: none)
    double size = 0.1;       // element size in the channel
    std::string output = "fsi-output";
    bool quiet = false;
  };

  /// A step that did not pass: the loop stops with exit code 3.
  struct StepFailure : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  class FsiMovingInterface
  {
  public:
    explicit FsiMovingInterface(const Options &options);
    void
    run();

  private:
    void
    make_initial_mesh();
    void
    move_body(unsigned int step);
    void
    check_exactness(unsigned int step) const;
    void
    setup_system();
    unsigned int
    solve_time_step();
    void
    output(unsigned int step);

    Options options;
    fsi::ChannelWithBody geometry;
    std::unique_ptr<intact::MovingMesh> moving;
    intact::VolumeMesh mesh; // the fluid mesh of this step, as arrays
    intact::RemeshReport last_remesh;
    double fluid_volume = 0; // of the current step, from the surface

    // Each step makes a new triangulation; the old one lives until the
    // field has been transferred from it.
    std::unique_ptr<Triangulation<3>> triangulation;
    FE_SimplexP<3> fe;
    MappingFE<3> mapping;
    std::unique_ptr<DoFHandler<3>> dof_handler;
    Vector<double> temperature;
    std::vector<std::pair<double, std::string>> pvd_entries;
    double time_step = 0.05, diffusivity = 0.05;
  };

  FsiMovingInterface::FsiMovingInterface(const Options &o)
    : options(o)
    , geometry(fsi::make_channel_with_body(4, 1, 1, 2 * o.size, 3))
    , fe(o.degree)
    , mapping(FE_SimplexP<3>(1))
  {}

  /**
   * The fluid mesh at t = 0: boundary recovery of the channel and the body
   * (a hole), then refinement to the element size (issues 3 and 6).
   */
  void
  FsiMovingInterface::make_initial_mesh()
  {
    intact::RecoveryOptions recovery;
    recovery.holes = {geometry.body_centre};
    intact::BoundaryRecovery r = intact::recover_boundary(geometry.surface, recovery);
    if (!r.report.success)
      throw StepFailure("the initial mesh could not be recovered: " + r.report.failures.front());
    intact::MeshRefinementOptions refinement;
    refinement.refinement.size = options.size;
    intact::refine_mesh(geometry.surface, r.mesh, refinement);
    moving = std::make_unique<intact::MovingMesh>(r.mesh, geometry.surface);
    mesh = moving->volume();
  }

  /// Step 1 and 2: the body to its place at @p step, the fluid remeshed around it.
  void
  FsiMovingInterface::move_body(const unsigned int step)
  {
    intact::RemeshOptions remesh;
    remesh.refinement.refinement.size = options.size; // the cavities keep the mesh's element size
    last_remesh = moving->move(geometry.body_vertices, fsi::body_positions(geometry, step), remesh);
    if (last_remesh.status == intact::RemeshStatus::failed)
      throw StepFailure("step " + std::to_string(step) + ": remeshing failed: " + last_remesh.reason);
    mesh = moving->volume();
  }

  /**
   * Step 3, independent of the remesher: the interface triangles are faces
   * with exactly the prescribed coordinates (bit for bit), each tet is
   * positive under exact predicates, and the tets fill the fluid exactly
   * (no overlap, no gap: the sum of their volumes is the channel's less
   * the body's).
   */
  void
  FsiMovingInterface::check_exactness(const unsigned int step) const
  {
    const std::vector<intact::Point3> prescribed = fsi::body_positions(geometry, step);
    for (std::size_t i = 0; i < prescribed.size(); ++i)
      if (mesh.points[geometry.body_vertices[i]] != prescribed[i])
        throw StepFailure("step " + std::to_string(step) + ": interface vertex " +
                          std::to_string(geometry.body_vertices[i]) + " is not where it was sent");
    std::unordered_map<intact::FaceKey, int, intact::FaceKeyHash> faces;
    double volume = 0;
    for (std::size_t i = 0; i < mesh.tets.size(); ++i)
      {
        const auto &t = mesh.tets[i];
        const auto &p = mesh.points;
        if (intact::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0)
          throw StepFailure("step " + std::to_string(step) + ": tet " + std::to_string(i) + " is not positive");
        volume += intact::signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
        for (unsigned int f = 0; f < 4; ++f)
          ++faces[intact::make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4])];
      }
    const intact::SurfaceMesh &s = moving->surface();
    double body = 0;
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      {
        const auto &t = s.triangles[k];
        const auto it = faces.find(intact::make_face_key(t[0], t[1], t[2]));
        if (it == faces.end() || it->second != 1)
          throw StepFailure("step " + std::to_string(step) + ": surface triangle " + std::to_string(k) +
                            " is not a boundary face of the fluid mesh");
        if (s.tags[k] == 4)
          body += intact::signed_volume({0, 0, 0}, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
      }
    const double expected = geometry.channel[0] * geometry.channel[1] * geometry.channel[2] - std::abs(body);
    if (std::abs(volume - expected) > 1e-9 * expected)
      throw StepFailure("step " + std::to_string(step) + ": the tets fill " + std::to_string(volume) +
                        " instead of the fluid's volume " + std::to_string(expected));
  }

  /// The triangulation and DoFs of the current mesh (material id = region,
  /// boundary id = surface tag).
  void
  FsiMovingInterface::setup_system()
  {
    triangulation = std::make_unique<Triangulation<3>>();
    intact::triangulation_from_mesh(mesh, moving->surface(), *triangulation);
    dof_handler = std::make_unique<DoFHandler<3>>(*triangulation);
    dof_handler->distribute_dofs(fe);
  }

  /**
   * Step 5: (M + dt k K) u = M u_old, with u_old the transferred field;
   * u = 1 on the body, 0 at the inlet and outlet.  Returns the CG
   * iterations; throws StepFailure if CG does not converge.
   */
  unsigned int
  FsiMovingInterface::solve_time_step()
  {
    AffineConstraints<double> constraints;
    VectorTools::interpolate_boundary_values(mapping, *dof_handler, 4, Functions::ConstantFunction<3>(1.0), constraints);
    VectorTools::interpolate_boundary_values(mapping, *dof_handler, 2, Functions::ZeroFunction<3>(), constraints);
    VectorTools::interpolate_boundary_values(mapping, *dof_handler, 3, Functions::ZeroFunction<3>(), constraints);
    constraints.close();
    DynamicSparsityPattern dsp(dof_handler->n_dofs());
    DoFTools::make_sparsity_pattern(*dof_handler, dsp, constraints, false);
    TrilinosWrappers::SparseMatrix matrix;
    matrix.reinit(dsp);
    const IndexSet all = complete_index_set(dof_handler->n_dofs());
    TrilinosWrappers::MPI::Vector rhs(all, MPI_COMM_WORLD), solution(all, MPI_COMM_WORLD);
    const QGaussSimplex<3> quadrature(options.degree + 1);
    FEValues<3> values(mapping, fe, quadrature, update_values | update_gradients | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> cell_matrix(n, n);
    Vector<double> cell_rhs(n);
    std::vector<double> old_values(quadrature.size());
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dof_handler->active_cell_iterators())
      {
        values.reinit(cell);
        values.get_function_values(temperature, old_values);
        cell_matrix = 0;
        cell_rhs = 0;
        for (const unsigned int q : values.quadrature_point_indices())
          for (const unsigned int i : values.dof_indices())
            {
              for (const unsigned int j : values.dof_indices())
                cell_matrix(i, j) += (values.shape_value(i, q) * values.shape_value(j, q) +
                                      time_step * diffusivity * values.shape_grad(i, q) * values.shape_grad(j, q)) *
                                     values.JxW(q);
              cell_rhs(i) += values.shape_value(i, q) * old_values[q] * values.JxW(q);
            }
        cell->get_dof_indices(indices);
        constraints.distribute_local_to_global(cell_matrix, cell_rhs, indices, matrix, rhs);
      }
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
    TrilinosWrappers::PreconditionAMG amg;
    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.higher_order_elements = options.degree > 1;
    amg.initialize(matrix, amg_data);
    SolverControl control(1000, 1e-10 * std::max(rhs.l2_norm(), 1e-300));
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    try
      {
        cg.solve(matrix, solution, rhs, amg);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        throw StepFailure("CG did not converge: residual " + std::to_string(e.last_residual) + " after " +
                          std::to_string(e.last_step) + " iterations");
      }
    temperature.reinit(dof_handler->n_dofs());
    for (types::global_dof_index i = 0; i < dof_handler->n_dofs(); ++i)
      temperature[i] = solution[i];
    constraints.distribute(temperature);
    for (const double u : temperature)
      if (!std::isfinite(u))
        throw StepFailure("the solution is not finite");
    return control.last_step();
  }

  /// Step 6: solution-NNNN.vtu (temperature, region) and solution.pvd.
  void
  FsiMovingInterface::output(const unsigned int step)
  {
    DataOut<3> data_out;
    data_out.attach_dof_handler(*dof_handler);
    data_out.add_data_vector(temperature, "temperature");
    data_out.build_patches(mapping, options.degree);
    std::ostringstream name;
    name << "solution-" << std::setw(4) << std::setfill('0') << step << ".vtu";
    intact::write_atomically(options.output + "/" + name.str(), [&](std::ostream &out) { data_out.write_vtu(out); });
    pvd_entries.emplace_back(step * time_step, name.str());
    intact::write_atomically(options.output + "/solution.pvd",
                             [&](std::ostream &out) { DataOutBase::write_pvd_record(out, pvd_entries); });
  }

  double
  worst_dihedral(const intact::VolumeMesh &m)
  {
    double worst = 180;
    for (const auto &t : m.tets)
      worst = std::min(worst, intact::min_dihedral_angle(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
    return worst;
  }

  /// The loop: move, remesh, check, transfer, solve, write; one line per step.
  void
  FsiMovingInterface::run()
  {
    using Clock = std::chrono::steady_clock;
    if (options.every > 0)
      std::filesystem::create_directories(options.output);
    make_initial_mesh();
    check_exactness(0);
    setup_system();
    temperature.reinit(dof_handler->n_dofs());
    if (!options.quiet)
      std::cout << "step 0: " << mesh.tets.size() << " tets, " << mesh.points.size() << " points, worst dihedral "
                << worst_dihedral(mesh) << ", " << geometry.body_vertices.size() << " interface vertices" << std::endl;
    if (options.every > 0)
      output(0);
    double remesh_seconds = 0, worst = 180;
    for (unsigned int step = 1; step <= options.steps; ++step)
      {
        const auto start = Clock::now();
        const intact::VolumeMesh old_mesh = mesh;
        std::unique_ptr<Triangulation<3>> old_triangulation = std::move(triangulation);
        std::unique_ptr<DoFHandler<3>> old_dofs = std::move(dof_handler);
        const Vector<double> old_temperature = temperature;

        move_body(step);
        check_exactness(step);
        setup_system();
        const intact::FieldTransferReport transfer =
          intact::transfer_field(old_mesh, *old_dofs, old_temperature, *dof_handler, temperature);
        old_dofs.reset(); // before its triangulation
        old_triangulation.reset();
        const unsigned int iterations = solve_time_step();
        const double mesh_worst = worst_dihedral(mesh);
        remesh_seconds += last_remesh.seconds;
        worst = std::min(worst, mesh_worst);
        if (!options.quiet)
          std::cout << "step " << step << ": " << mesh.tets.size() << " tets, cavity " << last_remesh.cavity_tets
                    << " -> " << last_remesh.new_tets << " tets, remesh " << std::fixed << std::setprecision(3)
                    << last_remesh.seconds << " s"
                    << (last_remesh.substeps > 1 ? " in " + std::to_string(last_remesh.substeps) + " substeps" : "")
                    << ", worst dihedral " << std::setprecision(2) << mesh_worst
                    << std::defaultfloat << ", interface exact (" << moving->surface().triangles.size()
                    << " triangles), transferred " << transfer.points << " values (" << transfer.outside
                    << " outside), CG " << iterations << ", step "
                    << std::setprecision(3) << std::chrono::duration<double>(Clock::now() - start).count() << " s"
                    << std::setprecision(6) << std::endl;
        if (options.every > 0 && step % options.every == 0)
          output(step);
      }
    std::cout << "done: " << options.steps << " steps, all checks passed; remeshing " << remesh_seconds
              << " s in all, worst dihedral angle over all steps " << worst << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  Options options;
  for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc)
          {
            std::cerr << "fsi-moving-interface: " << a << " needs a value\n";
            std::exit(1);
          }
        return argv[++i];
      };
      try
        {
          if (a == "--steps")
            options.steps = std::stoul(next());
          else if (a == "--degree")
            options.degree = std::stoul(next());
          else if (a == "--every")
            options.every = std::stoul(next());
          else if (a == "--size")
            options.size = std::stod(next());
          else if (a == "--output")
            options.output = next();
          else if (a == "--quiet")
            options.quiet = true;
          else
            {
              (a == "-h" || a == "--help" ? std::cout : std::cerr)
                << "usage: fsi-moving-interface [--steps N] [--degree 1|2] [--size H] [--every K (0: no "
                   "output)] [--output DIR] [--quiet]\n";
              return a == "-h" || a == "--help" ? 0 : 1;
            }
        }
      catch (const std::logic_error &)
        {
          std::cerr << "fsi-moving-interface: bad value for " << a << "\n";
          return 1;
        }
    }
  if (options.degree < 1 || options.degree > 2 || !(options.size > 0.01))
    {
      std::cerr << "fsi-moving-interface: --degree must be 1 or 2 and --size above 0.01\n";
      return 1;
    }
  try
    {
      FsiMovingInterface(options).run();
    }
  catch (const StepFailure &e)
    {
      std::cerr << "fsi-moving-interface: " << e.what() << "\n";
      return 3;
    }
  catch (const std::exception &e)
    {
      std::cerr << "fsi-moving-interface: " << e.what() << "\n";
      return 1;
    }
  return 0;
}
