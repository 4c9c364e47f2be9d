// The finite-element discretisation of the grains (private to fem/): a shared triangulation
// whose grains keep their own vertices (so that every cell edge between two grains is a pair
// of boundary faces), the vector Q_p element, the dof numbering (rank by rank), and the
// cell and face quadratures (Gauss in the cells, Gauss-Lobatto on the interfaces). dim = 2.
#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include "cellbreak/meshes/quad_mesh.hpp"

namespace cellbreak::fem {

using CellIterator = dealii::DoFHandler<2>::active_cell_iterator;

struct Discretisation {
  // `single_grain`: coincident vertices merged, no interfaces at all.
  Discretisation(const meshes::QuadMesh& mesh, int degree, bool single_grain);
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;

  dealii::parallel::shared::Triangulation<2> triangulation;
  dealii::FESystem<2> fe;
  dealii::MappingQ<2> mapping{1};
  dealii::DoFHandler<2> dof_handler;
  dealii::QGauss<2> cell_quadrature;
  dealii::QGaussLobatto<1> face_quadrature;
};

}  // namespace cellbreak::fem
