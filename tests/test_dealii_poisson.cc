// A deal.II solver on an intact mesh: Poisson with FE_SimplexP, MappingFE,
// QGaussSimplex and Trilinos AMG on the corpus elephant, against a
// non-polynomial manufactured solution, under global refinement.  A mesh
// with a wrong orientation, a lost face or an inverted cell breaks it
// (dependencies.md: inverted cells make CG diverge), and so did Steiner
// points relocated by 1e-16 (tets of volume 1e-18, negative once refined).
//
// Measured on the boundary points alone (INTACT_POISSON_UNREFINED=1): the
// finite element error falls at about 1.0 (P1) and 2.4 (P2), because that
// mesh is made of slivers, which global refinement keeps.  After
// refine_mesh() (issue 6: interior points, slivers removed) it falls at
// 1.50 then 1.33 (P1) and 2.42 (P2); the interpolation error at 1.8 and 2.7.
// The thresholds are those figures with a margin, not the element's optimum
// (2 and 3), which a finer graded mesh would need.
#define BOOST_TEST_MODULE dealii_poisson
#include <intact/dealii/triangulation_from_mesh.h>
#include <intact/io/read_off.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include <deal.II/base/function.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>

using namespace dealii;

namespace
{
  /// u = sin(x) cos(y) exp(z), so that -Laplace u = u.
  class Exact : public Function<3>
  {
  public:
    double
    value(const Point<3> &p, const unsigned int = 0) const override
    {
      return std::sin(p[0]) * std::cos(p[1]) * std::exp(p[2] / 4);
    }
  };

  /// -Laplace u for u above: (1 + 1 - 1/16) u.
  double
  rhs(const Point<3> &p)
  {
    return (2 - 1.0 / 16) * Exact().value(p);
  }

  struct Solution
  {
    double l2_error;
    unsigned int cg_iterations;
  };

  Solution
  solve(const Triangulation<3> &tria, const unsigned int degree)
  {
    const FE_SimplexP<3> fe(degree);
    const MappingFE<3> mapping(FE_SimplexP<3>(1));
    const QGaussSimplex<3> quadrature(degree + 1);
    DoFHandler<3> dofs(tria);
    dofs.distribute_dofs(fe);
    AffineConstraints<double> constraints;
    VectorTools::interpolate_boundary_values(mapping, dofs, 0, Exact(), constraints);
    constraints.close();
    DynamicSparsityPattern dsp(dofs.n_dofs());
    DoFTools::make_sparsity_pattern(dofs, dsp, constraints, false);
    TrilinosWrappers::SparseMatrix matrix;
    matrix.reinit(dsp);
    const IndexSet all = complete_index_set(dofs.n_dofs());
    TrilinosWrappers::MPI::Vector rhs_vector(all, MPI_COMM_WORLD), solution(all, MPI_COMM_WORLD);
    FEValues<3> values(mapping, fe, quadrature, update_values | update_gradients | update_JxW_values |
                                                  update_quadrature_points);
    FullMatrix<double> cell_matrix(fe.n_dofs_per_cell(), fe.n_dofs_per_cell());
    Vector<double> cell_rhs(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        values.reinit(cell);
        cell_matrix = 0;
        cell_rhs = 0;
        for (const unsigned int q : values.quadrature_point_indices())
          for (const unsigned int i : values.dof_indices())
            {
              for (const unsigned int j : values.dof_indices())
                cell_matrix(i, j) += values.shape_grad(i, q) * values.shape_grad(j, q) * values.JxW(q);
              cell_rhs(i) += values.shape_value(i, q) * rhs(values.quadrature_point(q)) * values.JxW(q);
            }
        cell->get_dof_indices(indices);
        constraints.distribute_local_to_global(cell_matrix, cell_rhs, indices, matrix, rhs_vector);
      }
    matrix.compress(VectorOperation::add);
    rhs_vector.compress(VectorOperation::add);
    TrilinosWrappers::PreconditionAMG amg;
    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.higher_order_elements = degree > 1;
    amg.initialize(matrix, amg_data);
    SolverControl control(5000, 1e-15 * rhs_vector.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(matrix, solution, rhs_vector, amg);
    Vector<double> u(dofs.n_dofs());
    for (types::global_dof_index i = 0; i < dofs.n_dofs(); ++i)
      u[i] = solution[i];
    constraints.distribute(u);
    Vector<float> error(tria.n_active_cells());
    VectorTools::integrate_difference(mapping, dofs, u, Exact(), error, QGaussSimplex<3>(degree + 2),
                                      VectorTools::L2_norm);
    Vector<double> interpolant(dofs.n_dofs());
    VectorTools::interpolate(mapping, dofs, Exact(), interpolant);
    Vector<float> ierror(tria.n_active_cells());
    VectorTools::integrate_difference(mapping, dofs, interpolant, Exact(), ierror, QGaussSimplex<3>(degree + 2),
                                      VectorTools::L2_norm);
    const double interpolation = VectorTools::compute_global_error(tria, ierror, VectorTools::L2_norm);
    BOOST_TEST_MESSAGE("  interpolation error " << interpolation << ", " << dofs.n_dofs() << " dofs");
    // The finite element solution is quasi-optimal: a few times the
    // interpolation error at most (a broken mesh or solve is far off).
    BOOST_TEST(VectorTools::compute_global_error(tria, error, VectorTools::L2_norm) < 5 * interpolation);
    return {VectorTools::compute_global_error(tria, error, VectorTools::L2_norm), control.last_step()};
  }

  struct Mpi
  {
    Mpi()
      : mpi(boost::unit_test::framework::master_test_suite().argc, boost::unit_test::framework::master_test_suite().argv,
            1)
    {}
    Utilities::MPI::MPI_InitFinalize mpi;
  };
  BOOST_TEST_GLOBAL_FIXTURE(Mpi);
} // namespace

BOOST_AUTO_TEST_CASE(converges_at_the_element_order)
{
  // INTACT_POISSON_MODEL=file.off runs the same study on another surface.
  const char *model = std::getenv("INTACT_POISSON_MODEL");
  const intact::SurfaceMesh s =
    intact::read_off(model ? std::string(model) : std::string(INTACT_CORPUS_DIR) + "/cgal/elephant.off");
  intact::BoundaryRecovery r = intact::recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  if (!std::getenv("INTACT_POISSON_UNREFINED"))
    intact::refine_mesh(s, r.mesh); // issue 6: interior points, slivers removed
  for (const unsigned int degree : {1u, 2u})
    {
      Triangulation<3> tria;
      intact::triangulation_from_mesh(r.mesh, s, tria);
      double previous = 0;
      for (unsigned int level = 0; level < (degree == 1 ? 3u : 2u); ++level)
        {
          if (level > 0)
            tria.refine_global(1);
          double smallest = 1e300;
          for (const auto &cell : tria.active_cell_iterators())
            smallest = std::min(smallest, cell->measure());
          BOOST_TEST(smallest > 0); // positive in floating point too, refined or not
          const Solution e = solve(tria, degree);
          BOOST_TEST_MESSAGE("P" << degree << " cells " << tria.n_active_cells() << " L2 error " << e.l2_error
                                 << " CG iterations " << e.cg_iterations);
          if (level > 0)
            {
              const double rate = std::log2(previous / e.l2_error);
              BOOST_TEST_MESSAGE("  rate " << rate);
              BOOST_TEST(rate > (degree == 1 ? (std::getenv("INTACT_POISSON_UNREFINED") ? 0.75 : 1.15) : 2.2));
            }
          previous = e.l2_error;
        }
    }
}
