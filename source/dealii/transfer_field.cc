#include <intact/base/exceptions.h>
#include <intact/dealii/transfer_field.h>

#include <deal.II/dofs/dof_accessor.h>
#include <deal.II/fe/fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <memory>
#include <optional>
#include <string>

namespace intact
{
  namespace
  {
    void
    check_element(const dealii::DoFHandler<3> &dofs, const char *which)
    {
      const auto &fe = dofs.get_fe();
      if (fe.n_components() != 1 || !fe.has_support_points() || !fe.reference_cell().is_simplex())
        throw Error(std::string("transfer_field: the ") + which + " field must be a scalar Lagrange element on tets (" +
                    fe.get_name() + " is not)");
    }

    /// The old active cells in tet order, after checking that cell i is tet i.
    std::vector<dealii::DoFHandler<3>::active_cell_iterator>
    cells_as_tets(const VolumeMesh &mesh, const dealii::DoFHandler<3> &dofs)
    {
      std::vector<dealii::DoFHandler<3>::active_cell_iterator> cells;
      cells.reserve(mesh.tets.size());
      for (const auto &cell : dofs.active_cell_iterators())
        {
          const std::size_t i = cells.size();
          bool same = i < mesh.tets.size() && cell->n_vertices() == 4;
          for (unsigned int j = 0; same && j < 4; ++j)
            same = cell->vertex_index(j) == mesh.tets[i][j];
          if (!same)
            throw Error("transfer_field: old cell " + std::to_string(i) +
                        " is not tet " + std::to_string(i) +
                        " of the old mesh (was the triangulation made by triangulation_from_mesh and not refined?)");
          cells.push_back(cell);
        }
      if (cells.size() != mesh.tets.size())
        throw Error("transfer_field: the old triangulation has " + std::to_string(cells.size()) + " cells, the old mesh " +
                    std::to_string(mesh.tets.size()) + " tets");
      return cells;
    }
  } // namespace

  FieldTransferReport
  transfer_field(const VolumeMesh &old_mesh,
                 const dealii::DoFHandler<3> &old_dofs,
                 const dealii::Vector<double> &old_values,
                 const dealii::DoFHandler<3> &new_dofs,
                 dealii::Vector<double> &new_values,
                 const TetLocator *locator)
  {
    check_element(old_dofs, "old");
    check_element(new_dofs, "new");
    if (old_values.size() != old_dofs.n_dofs())
      throw Error("transfer_field: the old field has " + std::to_string(old_values.size()) + " values for " +
                  std::to_string(old_dofs.n_dofs()) + " degrees of freedom");
    const auto old_cells = cells_as_tets(old_mesh, old_dofs);
    std::optional<TetLocator> own;
    if (locator == nullptr)
      locator = &own.emplace(old_mesh);

    const auto &old_fe = old_dofs.get_fe();
    const auto &new_fe = new_dofs.get_fe();
    const auto &unit_points = new_fe.get_unit_support_points();
    std::vector<dealii::types::global_dof_index> old_indices(old_fe.n_dofs_per_cell());
    std::vector<dealii::types::global_dof_index> new_indices(new_fe.n_dofs_per_cell());
    std::vector<bool> done(new_dofs.n_dofs(), false);
    new_values.reinit(new_dofs.n_dofs());
    FieldTransferReport report;
    for (const auto &cell : new_dofs.active_cell_iterators())
      {
        cell->get_dof_indices(new_indices);
        for (unsigned int j = 0; j < new_indices.size(); ++j)
          {
            if (done[new_indices[j]])
              continue;
            done[new_indices[j]] = true;
            // The affine map of the reference tet: vertex k at unit point e_k.
            const dealii::Point<3> &xi = unit_points[j];
            const double w[4] = {1 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]};
            Point3 x{0, 0, 0};
            for (unsigned int k = 0; k < 4; ++k)
              for (int d = 0; d < 3; ++d)
                x[d] += w[k] * cell->vertex(k)[d];
            const MeshLocation at = locator->locate(x);
            if (at.tet == invalid_tet)
              throw Error("transfer_field: the old mesh has no tets");
            ++report.points;
            if (!at.inside)
              {
                ++report.outside;
                report.max_outside_distance = std::max(report.max_outside_distance, at.distance);
              }
            const auto &old_cell = old_cells[at.tet];
            old_cell->get_dof_indices(old_indices);
            const dealii::Point<3> unit(at.barycentric[1], at.barycentric[2], at.barycentric[3]);
            double value = 0;
            for (unsigned int i = 0; i < old_indices.size(); ++i)
              value += old_values[old_indices[i]] * old_fe.shape_value(i, unit);
            new_values[new_indices[j]] = value;
          }
      }
    return report;
  }
} // namespace intact
