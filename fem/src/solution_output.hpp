// The displacement field as a .vtu (private to fem/): displacement, plane-stress stress
// components and von Mises per patch point, and the cell data grain_id (the sample cell of
// each quad) and, when given, fragment_id (the fragment of that sample cell). Collective:
// every rank builds the patches, rank 0 writes. No date in the file, so that two runs give
// byte-identical files.
#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/vector.h>

#include <filesystem>
#include <vector>

#include "discretisation.hpp"

namespace cellbreak::fem {

// fragment_of_cell: indexed by sample cell id (a quad's material id); empty: no array.
void write_solution_vtu(const Discretisation& d, const dealii::Vector<double>& u,
                        const dealii::SymmetricTensor<4, 2>& elasticity, int degree,
                        const std::vector<int>& fragment_of_cell, bool root,
                        const std::filesystem::path& path);

}  // namespace cellbreak::fem
