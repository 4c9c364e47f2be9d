// Verification drivers of the cohesive model: the intact elastic disk and the single
// interface between two square grains (fem_runs.hpp).
#include <cmath>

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

meshes::QuadMesh two_square_mesh(double side, int n) {
  meshes::QuadMesh mesh;
  for (int grain = 0; grain < 2; ++grain) {
    const int base = static_cast<int>(mesh.vertices.size());
    const double y0 = grain == 0 ? -side : 0.0;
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

}  // namespace

std::vector<TwoGrainState> run_two_grain_path(const TwoGrainSetup& two,
                                              const std::vector<meshes::Vec2>& path) {
  validate(two.parameters);
  ModelSetup setup;
  setup.mesh = two_square_mesh(two.side, two.divisions);
  setup.bonds.push_back({0, 1, 0, 0, two.side, {0.0, 1.0}});
  setup.material = two.material;
  setup.cell_size = two.side;
  setup.parameters = two.parameters;
  CohesiveModel model(setup);
  model.use_edges(-two.side, two.side, {0.0, 0.0});

  std::vector<TwoGrainState> states;
  meshes::Vec2 previous{0.0, 0.0};
  for (const auto& target : path) {
    // Sub-steps when Newton fails: halve the increment, up to 2^8 pieces.
    int pieces = 1;
    int done = 0;
    bool converged = true;
    meshes::Vec2 start = previous;
    while (done < pieces) {
      const double f = static_cast<double>(done + 1) / pieces;
      model.set_edge_direction(
          {start.x + f * (target.x - start.x), start.y + f * (target.y - start.y)});
      // Pseudo-time = length of the imposed path (IMPL-EX extrapolation ratio).
      model.set_step_size(std::hypot(target.x - start.x, target.y - start.y) / pieces);
      if (model.solve_displacement(1.0).converged) {
        model.commit();
        ++done;
        continue;
      }
      model.revert();
      if (pieces >= 256) {
        converged = false;
        break;
      }
      const double reached = static_cast<double>(done) / pieces;
      start = {start.x + reached * (target.x - start.x), start.y + reached * (target.y - start.y)};
      pieces = 2 * (pieces - done);
      done = 0;
    }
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

}  // namespace cellbreak::fem
