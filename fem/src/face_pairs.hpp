// The grain boundaries of the discretisation (private to fem/): the boundary faces of two
// different grains on the same segment, matched geometrically into face pairs that carry the
// interface law (with their quadrature points matched by coordinates), the remaining outer
// faces (platen contact, edge loading), and the outer boundary's extremes.
#pragma once

#include <deal.II/base/tensor.h>

#include <vector>

#include "cellbreak/meshes/sample.hpp"
#include "discretisation.hpp"

namespace cellbreak::fem {

// Two boundary faces of different grains on the same segment: side 0 is the lower grain
// (cell_i of the bond), whose outward normal is the bond normal.
struct FacePair {
  CellIterator cell0;
  CellIterator cell1;
  unsigned int face0 = 0;
  unsigned int face1 = 0;
  int bond = -1;
  std::vector<unsigned int> match;  // side-0 point q -> side-1 point match[q]
};

struct OuterFace {
  CellIterator cell;
  unsigned int face = 0;
  int platen = 0;  // +1 faces the top platen, -1 the bottom one
};

// The interface quadrature points, k = pair * n_face_points + q (side 0's numbering), in the
// reference configuration.
struct InterfacePoints {
  unsigned int per_pair = 0;
  std::vector<double> weight;                // JxW
  std::vector<dealii::Tensor<1, 2>> normal;  // side 0's outward normal
};

struct GrainBoundaries {
  std::vector<FacePair> pairs;
  std::vector<OuterFace> outer;
  InterfacePoints points;
  std::vector<double> outer_weight;  // JxW per outer-face point, face * n_face_points + q
};

// How the interface points are weighted: the face quadrature's JxW (a cohesive zone), or the
// DEM's two-point bond, lc/2 at each end of the shared edge and nothing inside
// (docs/fem.md "Interface points").
enum class InterfaceWeights { kQuadrature, kBondEnds };

// Throws InputError when two cells share an edge without a bond.
GrainBoundaries find_grain_boundaries(const Discretisation& d,
                                      const std::vector<meshes::Bond>& bonds,
                                      InterfaceWeights weights);

// The platen positions and the horizontal diameter's end points from the outer boundary.
struct BoundaryExtremes {
  double top = 0.0;                               // highest y
  double bottom = 0.0;                            // lowest y
  dealii::types::global_dof_index left_dof = 0;   // u_x at the lowest x
  dealii::types::global_dof_index right_dof = 0;  // u_x at the highest x
};
BoundaryExtremes boundary_extremes(const std::vector<OuterFace>& outer);

}  // namespace cellbreak::fem
