// Verification drivers of the cohesive model: the intact elastic disk, the single interface
// between two square grains and the column of square grains of the verification ladder
// (fem_runs.hpp).
#include <cmath>
#include <stdexcept>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/quad_mesh.hpp"
#include "cohesive_model.hpp"

namespace cellbreak::fem {

ModelSetup model_setup_for(const meshes::Sample& sample, const FemParameters& parameters) {
  ModelSetup setup;
  setup.mesh = meshes::build_quad_mesh(sample, parameters.refine);
  setup.bonds = sample.bonds;
  setup.material = sample.material;
  setup.parameters = parameters;
  double area = 0.0;
  for (std::size_t c = 0; c < sample.cells.size(); ++c)
    area += meshes::signed_area(meshes::cell_polygon(sample, static_cast<int>(c)));
  setup.cell_size = std::sqrt(area / static_cast<double>(sample.cells.size()));
  return setup;
}

ElasticDiskField solve_elastic_disk(const meshes::Sample& sample, const FemParameters& parameters,
                                    bool single_grain, double platen_displacement,
                                    const std::vector<meshes::Vec2>& points) {
  validate(parameters);
  ModelSetup setup = model_setup_for(sample, parameters);
  setup.single_grain = single_grain;
  // Caps far out of reach: the interfaces stay on their elastic penalty branch.
  setup.force_strength = setup.material.cn;
  setup.material.cn *= 1e9;
  setup.material.ct *= 1e9;
  CohesiveModel model(setup);
  model.use_platens(sample.loading.platen_friction);
  const NewtonReport report = model.solve_displacement(platen_displacement);
  if (!report.converged) throw std::runtime_error("fem: elastic disk: Newton did not converge");
  model.commit();
  ElasticDiskField field;
  const auto forces = model.platen_forces();
  field.force = forces[0];
  field.bottom_force = forces[1];
  field.stress = model.stress_at(points);
  field.n_dofs = model.n_dofs();
  field.interface_stiffness = model.interface_stiffness();
  return field;
}

namespace {

// `grains` squares of side `side` stacked along y from y = -side, n x n quads each.
meshes::QuadMesh square_column_mesh(double side, int n, int grains) {
  meshes::QuadMesh mesh;
  for (int grain = 0; grain < grains; ++grain) {
    const int base = static_cast<int>(mesh.vertices.size());
    const double y0 = (grain - 1) * side;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) mesh.vertices.push_back({side * i / n, y0 + side * j / n});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i;
        mesh.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
        mesh.quad_cell.push_back(grain);
      }
  }
  return mesh;
}

// Moves the driven edge from `from` to `to` in one load step, halving the increment when
// Newton fails (up to 2^8 pieces); false when even that fails (the model is left at the
// last converged piece).
bool drive_edge(CohesiveModel& model, meshes::Vec2 from, meshes::Vec2 to) {
  int pieces = 1;
  int done = 0;
  meshes::Vec2 start = from;
  while (done < pieces) {
    const double f = static_cast<double>(done + 1) / pieces;
    model.set_edge_direction({start.x + f * (to.x - start.x), start.y + f * (to.y - start.y)});
    // Pseudo-time = length of the imposed path (IMPL-EX extrapolation ratio).
    model.set_step_size(std::hypot(to.x - start.x, to.y - start.y) / pieces);
    if (model.solve_displacement(1.0).converged) {
      model.commit();
      ++done;
      continue;
    }
    model.revert();
    if (pieces >= 256) return false;
    const double reached = static_cast<double>(done) / pieces;
    start = {start.x + reached * (to.x - start.x), start.y + reached * (to.y - start.y)};
    pieces = 2 * (pieces - done);
    done = 0;
  }
  return true;
}

}  // namespace

std::vector<TwoGrainState> run_two_grain_path(const TwoGrainSetup& two,
                                              const std::vector<meshes::Vec2>& path) {
  validate(two.parameters);
  ModelSetup setup;
  setup.mesh = square_column_mesh(two.side, two.divisions, 2);
  setup.bonds.push_back({0, 1, 0, 0, two.side, {0.0, 1.0}});
  setup.material = two.material;
  setup.cell_size = two.side;
  setup.parameters = two.parameters;
  CohesiveModel model(setup);
  model.use_edges(-two.side, two.side, {0.0, 0.0});

  std::vector<TwoGrainState> states;
  meshes::Vec2 previous{0.0, 0.0};
  for (const auto& target : path) {
    const bool converged = drive_edge(model, previous, target);
    previous = target;
    const InterfaceTotals totals = model.interface_totals();
    TwoGrainState state;
    state.imposed = target;
    state.converged = converged;
    state.sigma = totals.sigma_mean;
    state.tau = -totals.tau_mean;  // t = (-1, 0) for the normal +y
    state.force = {state.tau * totals.length, state.sigma * totals.length};
    state.dissipated = totals.dissipated;
    state.viscous = model.viscous_dissipation();
    state.friction = totals.friction;
    state.broken_points = totals.broken_points;
    state.points = totals.points;
    state.max_penetration = totals.max_penetration;
    state.jump_n = totals.jump_n_mean;
    state.jump_t = -totals.jump_t_mean;
    states.push_back(state);
    if (!converged) break;
  }
  return states;
}

std::vector<GrainColumnState> run_grain_column_path(const GrainColumnSetup& column,
                                                    const std::vector<meshes::Vec2>& path) {
  validate(column.parameters);
  if (column.grains < 2) throw std::invalid_argument("fem: grain column: grains < 2");
  ModelSetup setup;
  setup.mesh = square_column_mesh(column.side, column.divisions, column.grains);
  for (int g = 0; g + 1 < column.grains; ++g)
    setup.bonds.push_back({g, g + 1, 0, 0, column.side, {0.0, 1.0}});
  setup.material = column.material;
  setup.cell_size = column.side;
  setup.parameters = column.parameters;
  CohesiveModel model(setup);
  model.use_edges(-column.side, (column.grains - 1) * column.side, {0.0, 0.0});

  std::vector<GrainColumnState> states;
  meshes::Vec2 previous{0.0, 0.0};
  for (const auto& target : path) {
    GrainColumnState state;
    state.imposed = target;
    state.converged = drive_edge(model, previous, target);
    previous = target;
    // bond_results: force on cell j (upper) by cell i (lower) in the frame n = +y,
    // t = (-1, 0), f_n > 0 compression.
    for (const meshes::BondResult& b : model.bond_results(setup.bonds.size()))
      state.interface_force.push_back({-b.f_t, b.f_n});
    state.broken_points = model.interface_totals().broken_points;
    states.push_back(state);
    if (!state.converged) break;
  }
  return states;
}

}  // namespace cellbreak::fem
