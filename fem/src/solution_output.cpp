// DataOut of the displacement, its stresses and the cell ids.
#include "solution_output.hpp"

#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cellbreak/meshes/atomic_file.hpp"

namespace cellbreak::fem {

using namespace dealii;

namespace {

// sigma_xx, sigma_yy, sigma_xy and von Mises (plane stress) from displacement gradients.
class StressPostprocessor : public DataPostprocessor<2> {
 public:
  explicit StressPostprocessor(const SymmetricTensor<4, 2>& c) : c_(c) {}
  void evaluate_vector_field(const DataPostprocessorInputs::Vector<2>& inputs,
                             std::vector<Vector<double>>& computed) const override {
    for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q) {
      SymmetricTensor<2, 2> strain;
      const auto& g = inputs.solution_gradients[q];
      strain[0][0] = g[0][0];
      strain[1][1] = g[1][1];
      strain[0][1] = 0.5 * (g[0][1] + g[1][0]);
      const SymmetricTensor<2, 2> s = c_ * strain;
      computed[q][0] = s[0][0];
      computed[q][1] = s[1][1];
      computed[q][2] = s[0][1];
      computed[q][3] = std::sqrt(s[0][0] * s[0][0] - s[0][0] * s[1][1] + s[1][1] * s[1][1] +
                                 3.0 * s[0][1] * s[0][1]);
    }
  }
  std::vector<std::string> get_names() const override {
    return {"stress_xx", "stress_yy", "stress_xy", "von_mises"};
  }
  std::vector<DataComponentInterpretation::DataComponentInterpretation>
  get_data_component_interpretation() const override {
    return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
        4, DataComponentInterpretation::component_is_scalar);
  }
  UpdateFlags get_needed_update_flags() const override { return update_gradients; }

 private:
  SymmetricTensor<4, 2> c_;
};

}  // namespace

void write_solution_vtu(const Discretisation& d, const Vector<double>& u,
                        const SymmetricTensor<4, 2>& elasticity, int degree,
                        const std::vector<int>& fragment_of_cell, bool root,
                        const std::filesystem::path& path) {
  DataOut<2> data_out;  // collective on a parallel triangulation: every rank builds it
  data_out.set_cell_selection(
      [](const Triangulation<2>& t) { return Triangulation<2>::cell_iterator(t.begin_active()); },
      [](const Triangulation<2>&, const Triangulation<2>::cell_iterator& cell) {
        Triangulation<2>::active_cell_iterator next(cell);
        ++next;
        return Triangulation<2>::cell_iterator(next);
      });
  data_out.attach_dof_handler(d.dof_handler);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      2, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(u, names, DataOut<2>::type_dof_data, kinds);
  const StressPostprocessor stress(elasticity);
  data_out.add_data_vector(u, stress);
  const auto n_cells = d.triangulation.n_active_cells();
  Vector<float> grain(n_cells);
  Vector<float> fragment(n_cells);
  for (const auto& cell : d.triangulation.active_cell_iterators()) {
    const auto id = static_cast<std::size_t>(cell->material_id());
    grain[cell->active_cell_index()] = static_cast<float>(id);
    if (fragment_of_cell.empty()) continue;
    if (id >= fragment_of_cell.size())
      throw std::invalid_argument(
          "fem: fragment_of_cell: " + std::to_string(fragment_of_cell.size()) +
          " entries, but the mesh has sample cell " + std::to_string(id));
    fragment[cell->active_cell_index()] = static_cast<float>(fragment_of_cell[id]);
  }
  data_out.add_data_vector(grain, "grain_id", DataOut<2>::type_cell_data);
  if (!fragment_of_cell.empty())
    data_out.add_data_vector(fragment, "fragment_id", DataOut<2>::type_cell_data);
  data_out.build_patches(d.mapping, static_cast<unsigned int>(degree));
  DataOutBase::VtkFlags flags;
  flags.print_date_and_time = false;  // byte-identical files from identical runs
  data_out.set_flags(flags);
  if (root) write_file_atomically(path, [&](std::ostream& out) { data_out.write_vtu(out); });
}

}  // namespace cellbreak::fem
