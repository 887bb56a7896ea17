/**
 * @file
 * Carries a finite element field from an old mesh to a new one: the step
 * between two solves of a time loop whose mesh was remeshed (remesh/).
 * Part of the library intact_dealii.
 *
 * Each support point of the new field is located in the old mesh by
 * intact's own TetLocator (exact inside test), not by deal.II 9.4.1's
 * point search, which tests the unit cube instead of the simplex
 * (../shared/notes/dependencies.md).  The old field is then evaluated
 * there; a point outside the old domain (the domain moved) takes the value
 * at its closest point in the nearest old cell.
 */
#pragma once

#include <intact/mesh/locate_in_mesh.h>
#include <intact/mesh/volume_mesh.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <cstddef>

namespace intact
{
  /// What transfer_field() did.
  struct FieldTransferReport
  {
    /// Support points of the new field evaluated.
    std::size_t points = 0;
    /// Those outside the old mesh (given the value at the nearest cell).
    std::size_t outside = 0;
    /// The largest distance from such a point to the old mesh.
    double max_outside_distance = 0;
  };

  /**
   * Fills @p new_values (resized to new_dofs.n_dofs()) with the field
   * @p old_values of @p old_dofs, interpolated at the support points of
   * @p new_dofs.  Both must use a scalar Lagrange element on tets
   * (FE_SimplexP of any degree) with affine cells; @p old_dofs' triangulation
   * must be the one triangulation_from_mesh() made of @p old_mesh (cell i is
   * tet i, same vertices), which is checked: intact::Error otherwise.
   * @p locator, if given, must be a locator of @p old_mesh (reuse it when
   * several fields move from the same mesh).
   */
  FieldTransferReport
  transfer_field(const VolumeMesh &old_mesh,
                 const dealii::DoFHandler<3> &old_dofs,
                 const dealii::Vector<double> &old_values,
                 const dealii::DoFHandler<3> &new_dofs,
                 dealii::Vector<double> &new_values,
                 const TetLocator *locator = nullptr);
} // namespace intact
