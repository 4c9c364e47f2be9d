// The Brazilian test by the cohesive-zone model: an elastic probe step under platen
// displacement, then indirect displacement control on the lateral expansion of the
// horizontal diameter (it grows monotonically through the snap-back of central splitting),
// step cutting when Newton fails, the failure criterion of meshes/failure_monitor.hpp
// (split into fragments, or the reaction below stop_fraction of its maximum), the state of
// Fc kept as a snapshot, and the outputs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/bond_force.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/vtk_output.hpp"
#include "cohesive_model.hpp"

namespace cellbreak::fem {
namespace {

struct CurveRow {
  int step = 0;
  double lambda = 0.0;
  double lateral = 0.0;
  double force_top = 0.0;
  double force_bottom = 0.0;
  int broken_bonds = 0;
  int yielding_bonds = 0;
  double platen_work = 0.0;
  double elastic = 0.0;
  double dissipated = 0.0;
  double friction = 0.0;
  double viscous = 0.0;
  int newton = 0;
};

meshes::Energies energies_of(const CohesiveModel& model, const InterfaceTotals& totals,
                             double platen_work) {
  meshes::Energies e;
  e.platen_work = platen_work;
  e.elastic = model.bulk_elastic_energy() + totals.elastic;
  e.bond_dissipation = totals.dissipated;
  e.friction_dissipation = totals.friction + model.platen_friction();
  e.viscous = model.viscous_dissipation();
  return e;
}

std::string curve_text(const std::vector<CurveRow>& rows) {
  std::ostringstream out;
  out << "time,platen_displacement,force_top,force_bottom,broken_bonds,yielding_bonds,"
         "platen_work,elastic,bond_dissipation,friction_dissipation,viscous,lateral_expansion,"
         "newton_iterations,step\n";
  for (const auto& r : rows)
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.lambda, r.lambda,
                       r.force_top, r.force_bottom, r.broken_bonds, r.yielding_bonds, r.platen_work,
                       r.elastic, r.dissipated, r.friction, r.viscous, r.lateral, r.newton, r.step);
  return out.str();
}

}  // namespace

meshes::Result run_brazilian(const meshes::Sample& sample, const FemParameters& parameters,
                             const std::filesystem::path& output_dir,
                             const std::string& sample_path) {
  validate(parameters);
  if (sample.material.law != "plateau")
    throw InputError(sample_path + ": material.law: fem implements 'plateau' only, got '" +
                     sample.material.law + "'");
  const auto wall_start = std::chrono::steady_clock::now();
  const ModelSetup setup = model_setup_for(sample, parameters);
  CohesiveModel model(setup);
  model.use_platens(sample.loading.platen_friction);
  const bool outputs = !output_dir.empty();
  const bool write = model.is_root() && outputs;
  const std::filesystem::path vtk_dir = output_dir / "vtk";
  if (write) std::filesystem::create_directories(vtk_dir);

  const double d = sample.diameter;
  const double cn = sample.material.cn;
  const double force_estimate = 0.5 * std::numbers::pi * d * cn;  // sigma_c = Cn

  std::vector<CurveRow> rows(1);
  std::vector<int> newton_per_step;
  std::vector<std::pair<int, meshes::PvdEntry>> pvd;  // (step, entry)
  double platen_work = 0.0;
  int step_cuts = 0;
  meshes::StopReason stop_reason = meshes::StopReason::kMaxSteps;
  meshes::FailureMonitor failure(sample, {.split_fraction = parameters.split_fraction,
                                          .steps_after_failure = parameters.steps_after_failure});
  std::vector<char> cohesive(sample.bonds.size(), 1);
  // The failure criterion on the committed state of `step` (every rank alike).
  const auto observe = [&](int step, double force) {
    const auto bonds = model.bond_results(sample.bonds.size());
    for (std::size_t b = 0; b < bonds.size(); ++b)
      cohesive[b] = meshes::is_cohesive(bonds[b].state);
    return failure.observe(
        {.step = step,
         .cohesive = &cohesive,
         .equilibrium_lost =
             failure.peak_step() >= 0 && force < parameters.stop_fraction * failure.peak_force(),
         .counts_for_strength = true,
         .strength_force = force,
         .carried_force = force});
  };

  const auto record = [&](int step, int newton) {
    const auto forces = model.platen_forces();
    const InterfaceTotals totals = model.interface_totals();
    const CurveRow& last = rows.back();
    platen_work += 0.5 * (forces[0] + last.force_top) * (model.lambda() - last.lambda);
    CurveRow row;
    row.step = step;
    row.lambda = model.lambda();
    row.lateral = model.lateral_expansion();
    row.force_top = forces[0];
    row.force_bottom = forces[1];
    row.broken_bonds = totals.broken_bonds;
    row.yielding_bonds = totals.yielding_bonds;
    row.platen_work = platen_work;
    row.elastic = model.bulk_elastic_energy() + totals.elastic;
    row.dissipated = totals.dissipated;
    row.friction = totals.friction + model.platen_friction();
    row.viscous = model.viscous_dissipation();
    row.newton = newton;
    rows.push_back(row);
    newton_per_step.push_back(newton);
  };
  const auto output = [&](int step) {
    if (!outputs) return;
    const std::string solution = fmt::format("solution_{:04d}.vtu", step);
    const std::string interfaces = fmt::format("interfaces_{:04d}.vtp", step);
    model.write_solution_vtu(vtk_dir / solution);
    if (!write) return;
    meshes::write_interfaces_vtp(model.interface_segments(), vtk_dir / interfaces);
    std::erase_if(pvd, [&](const auto& e) { return e.first == step; });  // written twice
    // ParaView time = load-step number: unique and increasing (the load parameter is not
    // monotonic past the peak).
    pvd.push_back({step, {static_cast<double>(step), solution, 0}});
    pvd.push_back({step, {static_cast<double>(step), interfaces, 1}});
  };

  // Elastic probe under platen displacement: gives the lateral expansion per unit force.
  const double probe = 0.02 * force_estimate / sample.material.young;
  model.set_step_size(0.0);
  NewtonReport report = model.solve_displacement(probe);
  if (!report.converged)
    throw std::runtime_error("fem: Newton failed on the elastic probe step (check the mesh)");
  model.commit();
  int step = 1;
  record(step, report.iterations);
  const double probe_force = model.platen_forces()[0];
  if (!(probe_force > 0.0) || !(model.lateral_expansion() > 0.0))
    throw std::runtime_error("fem: the platens do not load the disk (no contact force)");
  // Control: lateral expansion + weight * platen displacement, the weight a quarter of
  // the elastic ratio (the lateral expansion dominates, as it must past the peak).
  const double weight = 0.25 * model.lateral_expansion() / model.lambda();
  const double nominal =
      model.control_value(weight) / probe_force * force_estimate / parameters.steps_to_peak;

  int peak_step = step;
  ModelSnapshot peak = model.snapshot();
  meshes::Energies peak_energies = energies_of(model, model.interface_totals(), platen_work);
  observe(step, probe_force);
  double increment = nominal;
  int consecutive_cuts = 0;
  if (parameters.output_every > 0) output(step);
  while (step < parameters.max_steps) {
    model.set_step_size(increment);
    report = model.solve_lateral(model.control_value(weight) + increment, weight);
    if (!report.converged) {
      model.revert();
      ++step_cuts;
      if (++consecutive_cuts > parameters.max_cuts) {
        stop_reason = meshes::StopReason::kNewtonFailed;
        break;
      }
      increment *= 0.5;
      continue;
    }
    model.commit();
    ++step;
    record(step, report.iterations);
    consecutive_cuts = 0;
    increment = std::min(nominal, 1.5 * increment);
    const double force = model.platen_forces()[0];
    if (!std::isfinite(force) || !std::isfinite(model.lambda()) ||
        !std::isfinite(model.lateral_expansion())) {
      stop_reason = meshes::StopReason::kNonFinite;
      break;
    }
    const meshes::StepVerdict verdict = observe(step, force);
    if (verdict.new_peak) {
      peak_step = step;
      peak = model.snapshot();
      peak_energies = energies_of(model, model.interface_totals(), platen_work);
    }
    const bool periodic = parameters.output_every > 0 && step % parameters.output_every == 0;
    if (periodic || verdict.failed_now) output(step);
    if (verdict.stop) {
      stop_reason = meshes::StopReason::kFailed;
      break;
    }
  }
  const int last_step = step;
  const meshes::Energies final_energies = energies_of(model, model.interface_totals(), platen_work);
  output(last_step);

  // The state described by the result file is the peak.
  model.restore(peak);
  output(peak_step);

  meshes::Result result;
  result.method = "fem";
  result.law = sample.material.law;
  result.stop_reason = stop_reason;
  result.sample = meshes::summarise_sample(sample, sample_path);
  failure.fill(result.peak);
  result.peak.time = model.lambda();
  result.peak.platen_displacement = model.lambda();
  result.peak.step = peak_step;
  meshes::fill_peak_stresses(result.peak, d, cn);
  result.energies = final_energies;
  result.energies_at_peak = peak_energies;
  result.bonds = model.bond_results(sample.bonds.size());
  std::vector<meshes::Vec2> centroids;
  for (std::size_t c = 0; c < sample.cells.size(); ++c)
    centroids.push_back(meshes::centroid(meshes::cell_polygon(sample, static_cast<int>(c))));
  for (std::size_t b = 0; b < sample.bonds.size(); ++b) {
    const auto& bond = sample.bonds[b];
    auto& r = result.bonds[b];
    r.cell_i = bond.cell_i;
    r.cell_j = bond.cell_j;
    r.length = bond.length;
    r.branch = centroids[static_cast<std::size_t>(bond.cell_j)] -
               centroids[static_cast<std::size_t>(bond.cell_i)];
    r.force = {-r.force.x, -r.force.y};  // bond_results gives the force on cell i
    const meshes::BondForceComponents c = meshes::bond_force_components(r.force, bond.normal);
    r.f_n = c.f_n;
    r.f_t = c.f_t;
  }

  const auto& stats = model.statistics();
  long newton_total = 0;
  for (const int n : newton_per_step) newton_total += n;
  result.solver_settings = to_json(parameters);
  result.solver_settings["interface_stiffness"] = model.interface_stiffness();
  result.solver_settings["cell_size"] = setup.cell_size;
  result.solver_settings["platen_friction"] = sample.loading.platen_friction;
  result.solver_settings["tangent_grounding"] = 1e-9 * sample.material.young;
  result.solver_statistics = nlohmann::json{{"dofs", model.n_dofs()},
                                            {"load_steps", last_step},
                                            {"newton_iterations", newton_total},
                                            {"newton_iterations_per_step", newton_per_step},
                                            {"step_cuts", step_cuts},
                                            {"linear_solves", stats.linear_solves},
                                            {"linear_iterations", stats.linear_iterations},
                                            {"mpi_ranks", model.n_ranks()},
                                            {"interface_points", model.interface_totals().points}};
  result.timings = nlohmann::json{
      {"assembly_seconds", stats.assembly_seconds},
      {"solve_seconds", stats.solve_seconds},
      {"wall_seconds",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count()}};
  result.curve_csv = "curve.csv";
  result.pvd = "vtk/fem.pvd";
  if (write) {
    std::sort(pvd.begin(), pvd.end(), [](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && a.second.part < b.second.part);
    });
    std::vector<meshes::PvdEntry> entries;
    for (const auto& e : pvd) entries.push_back(e.second);
    meshes::write_pvd(entries, vtk_dir / "fem.pvd");
    write_file_atomically(output_dir / "curve.csv", curve_text(rows));
    meshes::write_result(result, output_dir / "result.json");
  }
  return result;
}

}  // namespace cellbreak::fem
