// The grains' triangulation from the quad mesh, the element and the dof numbering.
#include "discretisation.hpp"

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_tools.h>

#include <vector>

namespace cellbreak::fem {

using namespace dealii;

namespace {

void build_triangulation(const meshes::QuadMesh& mesh, bool single_grain,
                         parallel::shared::Triangulation<2>& triangulation) {
  std::vector<Point<2>> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vertices.emplace_back(v.x, v.y);
  std::vector<CellData<2>> cells(mesh.quads.size());
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& quad = mesh.quads[q];  // counter-clockwise -> deal.II lexicographic
    cells[q].vertices = {static_cast<unsigned int>(quad[0]), static_cast<unsigned int>(quad[1]),
                         static_cast<unsigned int>(quad[3]), static_cast<unsigned int>(quad[2])};
    cells[q].material_id = static_cast<types::material_id>(mesh.quad_cell[q]);
  }
  SubCellData subcell_data;
  if (single_grain) {
    std::vector<unsigned int> considered;
    GridTools::delete_duplicated_vertices(vertices, cells, subcell_data, considered);
    GridTools::delete_unused_vertices(vertices, cells, subcell_data);
  }
  GridTools::consistently_order_cells(cells);
  triangulation.create_triangulation(vertices, cells, subcell_data);
}

}  // namespace

Discretisation::Discretisation(const meshes::QuadMesh& mesh, int degree, bool single_grain)
    : triangulation(MPI_COMM_WORLD),
      fe(FE_Q<2>(static_cast<unsigned int>(degree)), 2),
      cell_quadrature(static_cast<unsigned int>(degree) + 1),
      face_quadrature(static_cast<unsigned int>(degree) + 1) {
  build_triangulation(mesh, single_grain, triangulation);
  dof_handler.reinit(triangulation);
  dof_handler.distribute_dofs(fe);
  DoFRenumbering::subdomain_wise(dof_handler);
}

}  // namespace cellbreak::fem
