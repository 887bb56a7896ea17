// Field transfer between two different meshes of one domain (issue 7):
// intact's own point location, then the old FE_SimplexP field evaluated at
// the new support points.  A wrong tet, wrong barycentric coordinates or a
// wrong vertex order would break the exact cases below; the non-polynomial
// field is the one that exposes deal.II 9.4.1's point search
// (shared/notes/dependencies.md beside the checkout), so it is measured against an error
// estimate that does not use point location at all.
#define BOOST_TEST_MODULE field_transfer
#include "test_support.h"

#include <intact/base/exceptions.h>
#include <intact/dealii/transfer_field.h>
#include <intact/dealii/triangulation_from_mesh.h>
#include <intact/geometry/predicates.h>
#include <intact/recovery/recover_boundary.h>
#include <intact/refinement/refine_mesh.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace dealii;

namespace
{
  /// A sphere-like surface of radius 1 (octahedron subdivided 3 times).
  const intact::SurfaceMesh &
  ball()
  {
    static const intact::SurfaceMesh s = intact::testing::radial_surface(3, [](const auto &) { return 1.0; });
    return s;
  }

  /// A mesh of ball() refined to interior size @p size.
  intact::VolumeMesh
  mesh_of_ball(const double size)
  {
    intact::BoundaryRecovery r = intact::recover_boundary(ball());
    BOOST_TEST_REQUIRE(r.report.success);
    intact::MeshRefinementOptions options;
    options.refinement.size = size;
    intact::refine_mesh(ball(), r.mesh, options);
    return r.mesh;
  }

  class Linear : public Function<3>
  {
  public:
    double
    value(const Point<3> &p, const unsigned int = 0) const override
    {
      return 1 + 2 * p[0] - 3 * p[1] + 0.5 * p[2];
    }
  };

  class Quadratic : public Function<3>
  {
  public:
    double
    value(const Point<3> &p, const unsigned int = 0) const override
    {
      return p[0] * p[1] - 2 * p[2] * p[2] + p[0] + 0.25;
    }
  };

  class Wavy : public Function<3>
  {
  public:
    double
    value(const Point<3> &p, const unsigned int = 0) const override
    {
      return std::sin(3 * p[0]) * std::cos(2 * p[1]) * std::exp(p[2]);
    }
  };

  /// A mesh with its triangulation, DoFs and the interpolant of a function.
  struct Field
  {
    Field(const intact::VolumeMesh &m, const unsigned int degree, const Function<3> *f)
      : mesh(m)
      , fe(degree)
    {
      intact::triangulation_from_mesh(mesh, ball(), tria);
      dofs.reinit(tria);
      dofs.distribute_dofs(fe);
      values.reinit(dofs.n_dofs());
      if (f)
        VectorTools::interpolate(MappingFE<3>(FE_SimplexP<3>(1)), dofs, *f, values);
    }
    intact::VolumeMesh mesh;
    FE_SimplexP<3> fe;
    Triangulation<3> tria;
    DoFHandler<3> dofs;
    Vector<double> values;
  };

  /// The largest |f - u_h| at the support points of @p field.
  double
  max_error_at_support_points(const Field &field, const Function<3> &f)
  {
    const MappingFE<3> mapping(FE_SimplexP<3>(1));
    std::map<types::global_dof_index, Point<3>> map;
    DoFTools::map_dofs_to_support_points(mapping, field.dofs, map);
    double worst = 0;
    for (const auto &[i, x] : map)
      worst = std::max(worst, std::abs(field.values[i] - f.value(x)));
    return worst;
  }

  /// The largest |f - u_h| at Gauss points of every cell: an estimate of
  /// the sup-norm interpolation error that uses no point location.
  double
  interpolation_error_estimate(const Field &field, const Function<3> &f)
  {
    const MappingFE<3> mapping(FE_SimplexP<3>(1));
    FEValues<3> v(mapping, field.fe, QGaussSimplex<3>(4), update_values | update_quadrature_points);
    std::vector<double> u(v.n_quadrature_points);
    double worst = 0;
    for (const auto &cell : field.dofs.active_cell_iterators())
      {
        v.reinit(cell);
        v.get_function_values(field.values, u);
        for (unsigned int q = 0; q < u.size(); ++q)
          worst = std::max(worst, std::abs(u[q] - f.value(v.quadrature_point(q))));
      }
    return worst;
  }

  double
  transfer(const Field &from, Field &to, intact::FieldTransferReport *report = nullptr)
  {
    const intact::FieldTransferReport r = intact::transfer_field(from.mesh, from.dofs, from.values, to.dofs, to.values);
    if (report)
      *report = r;
    return r.points;
  }
} // namespace

BOOST_AUTO_TEST_CASE(the_element_space_moves_exactly)
{
  const intact::VolumeMesh coarse = mesh_of_ball(0.5), fine = mesh_of_ball(0.25);
  BOOST_TEST_REQUIRE(coarse.tets.size() != fine.tets.size()); // two different meshes
  const Linear linear;
  const Quadratic quadratic;
  for (const unsigned int degree : {1u, 2u})
    {
      const Function<3> &f = degree == 1 ? static_cast<const Function<3> &>(linear) : quadratic;
      const Field old_field(coarse, degree, &f);
      Field new_field(fine, degree, nullptr);
      intact::FieldTransferReport report;
      transfer(old_field, new_field, &report);
      BOOST_TEST(report.points == new_field.dofs.n_dofs());
      // Same boundary: a point is outside only by the rounding of its
      // coordinates (P2 points on boundary edges).
      BOOST_TEST(report.max_outside_distance < 1e-12);
      const double error = max_error_at_support_points(new_field, f);
      BOOST_TEST_MESSAGE("P" << degree << ": " << report.points << " points, max error " << error);
      BOOST_TEST(error < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(a_wavy_field_moves_with_the_old_interpolation_error)
{
  const Wavy wavy;
  const intact::VolumeMesh target = mesh_of_ball(0.2);
  for (const unsigned int degree : {1u, 2u})
    {
      double previous = 0;
      for (const double size : {0.5, 0.25})
        {
          const Field old_field(mesh_of_ball(size), degree, &wavy);
          Field new_field(target, degree, nullptr);
          transfer(old_field, new_field);
          const double error = max_error_at_support_points(new_field, wavy);
          const double estimate = interpolation_error_estimate(old_field, wavy);
          BOOST_TEST_MESSAGE("P" << degree << " old size " << size << " (" << old_field.mesh.tets.size()
                                 << " tets): transfer error " << error << ", old interpolation error at Gauss points "
                                 << estimate);
          // The transferred value is the old interpolant: its error is the
          // old mesh's interpolation error, up to where the sup is reached.
          BOOST_TEST(error <= 2 * estimate);
          BOOST_TEST(error > 0);
          if (previous > 0)
            BOOST_TEST_MESSAGE("  falls by " << previous / error);
          previous = error;
        }
    }
}

BOOST_AUTO_TEST_CASE(points_outside_the_old_domain_take_the_nearest_cell)
{
  intact::VolumeMesh moved = mesh_of_ball(0.5);
  for (auto &p : moved.points)
    for (double &x : p)
      x *= 1.05;
  const Linear linear;
  const Field old_field(mesh_of_ball(0.5), 1, &linear);
  Field new_field(moved, 1, nullptr);
  intact::FieldTransferReport report;
  transfer(old_field, new_field, &report);
  BOOST_TEST(report.outside > 0u);
  BOOST_TEST(report.max_outside_distance <= 0.0501);
  // Each outside value is the field at a point of the old ball, within
  // 0.05 of the new point: |grad| = sqrt(4 + 9 + 0.25) bounds the change.
  BOOST_TEST(max_error_at_support_points(new_field, linear) <= 0.0501 * std::sqrt(13.25) + 1e-12);
}

BOOST_AUTO_TEST_CASE(a_triangulation_not_made_of_the_mesh_is_refused)
{
  const intact::VolumeMesh m = mesh_of_ball(0.5);
  Field old_field(m, 1, nullptr);
  old_field.tria.refine_global(1); // cell i is no longer tet i
  old_field.dofs.distribute_dofs(old_field.fe);
  old_field.values.reinit(old_field.dofs.n_dofs());
  Field new_field(m, 1, nullptr);
  BOOST_CHECK_THROW(transfer(old_field, new_field), intact::Error);
}

BOOST_AUTO_TEST_CASE(the_locator_is_exact_on_shared_faces_and_finds_the_nearest_tet)
{
  // Two tets on the face (1, 2, 3): tet 0 below x + y + z = 1, tet 1 above.
  intact::VolumeMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{0, 1, 2, 3}, {4, 3, 2, 1}};
  m.regions = {0, 0};
  BOOST_TEST_REQUIRE(intact::orient3d(m.points[4], m.points[3], m.points[2], m.points[1]) == 1);
  const intact::TetLocator locator(m);
  const auto on_face = locator.locate({0.25, 0.25, 0.5}); // exactly on the shared face
  BOOST_TEST(on_face.inside);
  BOOST_TEST(on_face.tet == 0u); // the lowest index of the two
  BOOST_TEST(on_face.barycentric[0] == 0.0);
  const auto above = locator.locate({0.6, 0.6, 0.6});
  BOOST_TEST(above.inside);
  BOOST_TEST(above.tet == 1u);
  const auto outside = locator.locate({-1, 0, 0});
  BOOST_TEST(!outside.inside);
  BOOST_TEST(outside.tet == 0u);
  BOOST_TEST(outside.distance == 1.0);
  BOOST_TEST(outside.barycentric[0] == 1.0);
  BOOST_CHECK_THROW(locator.locate({std::nan(""), 0, 0}), intact::Error);
}
