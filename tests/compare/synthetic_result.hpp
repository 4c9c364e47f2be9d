// Synthetic run outputs for the compare tests, written with meshes' writers: a result.json
// (plus curve.csv, an interfaces .vtp and a .pvd) that is a deterministic function of the
// sample. Strength: sigma_yy/Cn = F * (1.55 + 0.12 (eta - 1) (1 - cos 2(theta - 25 deg)) / 2
// + 0.01 configuration). Bond forces: compression along the branch scaled by
// (n'_y^2 + 0.2); bonds whose edge crosses the vertical strip |x| < d/20 are broken.
#pragma once

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::compare::testing {

inline double synthetic_strength(double eta, double theta_deg, int configuration, double factor) {
  const double theta = theta_deg * std::numbers::pi / 180.0;
  return factor *
         (1.55 +
          0.12 * (eta - 1.0) * (1.0 - std::cos(2.0 * (theta - 25.0 * std::numbers::pi / 180))) / 2 +
          0.01 * configuration);
}

// The force curve: steps 0..4, F = (0, 0.5, 1, 0.4, 0.3) x the peak force, failure at step
// 2, in each solver's curve.csv layout (columns in their order, with some of the others).
// DEM: t = time = 1e-5 (step + 1) s, F = bottom_force (applied_force: the load column). FEM: F =
// force_top, and a `time` column (load parameter 0, 0.5, 1, 0.9, 0.8) that is not monotonic past
// the peak.
inline constexpr int kSyntheticFailureStep = 2;
inline std::string synthetic_curve_csv(const std::string& method, double peak_force) {
  const double shape[5] = {0.0, 0.5, 1.0, 0.4, 0.3};
  const double load[5] = {0.0, 0.5, 1.0, 0.9, 0.8};
  std::string csv = method == "dem"
                        ? "step,time,platen_displacement,applied_force,top_force,bottom_force\n"
                        : "time,platen_displacement,force_top,force_bottom,step\n";
  for (int k = 0; k < 5; ++k) {
    const double f = shape[k] * peak_force;
    csv += method == "dem" ? std::to_string(k) + "," + std::to_string(1e-5 * (k + 1)) + ",0," +
                                 std::to_string(load[k] * peak_force) + "," +
                                 std::to_string(1.01 * f) + "," + std::to_string(f) + "\n"
                           : std::to_string(load[k]) + ",0," + std::to_string(f) + "," +
                                 std::to_string(0.99 * f) + "," + std::to_string(k) + "\n";
  }
  return csv;
}

// Writes DIR/result.json and its companions for `sample` (read from `sample_path`).
// Without `failed`, the run reached its step budget undetected (criterion none): its peak is
// only a lower bound. With `integration` ("converged" or "unconverged") the result carries a
// measured integration check (error 0.005 or 0.05 against a bound of 0.01), else none.
inline void write_synthetic_run(const meshes::Sample& sample,
                                const std::filesystem::path& sample_path, const std::string& method,
                                double factor, const std::filesystem::path& dir, bool failed = true,
                                const std::string& integration = "") {
  using namespace cellbreak::meshes;
  const auto& g = sample.generation;
  const double s = synthetic_strength(g.eta_target, g.theta_deg, g.configuration, factor);
  Result r;
  r.method = method;
  r.law = sample.material.law;
  r.stop_reason = meshes::StopReason::kFailed;
  r.sample = summarise_sample(sample, sample_path.string());
  r.peak.found = true;
  r.peak.criterion = meshes::FailureCriterion::kSplit;
  r.peak.step = kSyntheticFailureStep;
  r.peak.failure_step = kSyntheticFailureStep;
  r.peak.fragment_count = 2;
  r.peak.force = s * sample.material.cn * sample.diameter;
  fill_peak_stresses(r.peak, sample.diameter, sample.material.cn);
  if (!failed) {
    r.stop_reason = meshes::StopReason::kMaxSteps;
    r.peak.found = false;
    r.peak.criterion = meshes::FailureCriterion::kNone;
    r.peak.failure_step = -1;
  }
  std::vector<InterfaceSegment> segments;
  double broken_length = 0;
  for (std::size_t b = 0; b < sample.bonds.size(); ++b) {
    const Bond& bond = sample.bonds[b];
    const Vec2 ci = r.sample.cell_centroids[bond.cell_i], cj = r.sample.cell_centroids[bond.cell_j];
    const Vec2 l = cj - ci;
    const double len = norm(l);
    const Vec2 n{l.x / len, l.y / len};
    const Vec2 p0 = sample.vertices[bond.v0], p1 = sample.vertices[bond.v1];
    BondResult br;
    br.cell_i = bond.cell_i;
    br.cell_j = bond.cell_j;
    br.branch = l;
    br.length = bond.length;
    const bool broken = (p0.x < 0) != (p1.x < 0) && std::abs(p0.y) < 0.5 * sample.diameter &&
                        std::abs(0.5 * (p0.x + p1.x)) < sample.diameter / 20;
    br.state = broken ? BondStateKind::kBroken : BondStateKind::kIntact;
    const double magnitude = broken ? 0.0 : r.peak.force * (n.y * n.y + 0.2) / 10.0;
    br.force = {magnitude * n.x, magnitude * n.y};  // on j by i: compression pushes j along +n
    br.f_n = magnitude;
    if (broken) {
      br.w = 2 * sample.material.gamma;
      broken_length += bond.length;
    }
    r.bonds.push_back(br);
    segments.push_back(
        {p0, p1, static_cast<int>(b), br.state, broken ? 1.0 : 0.0, magnitude / bond.length, 0.0});
  }
  r.energies.bond_dissipation = 2 * sample.material.gamma * broken_length;
  r.energies_at_peak = r.energies;
  std::filesystem::create_directories(dir / "vtk");
  write_interfaces_vtp(segments, dir / "vtk" / "interfaces_0000.vtp");
  write_pvd({{0.0, "interfaces_0000.vtp", 0}}, dir / "vtk" / "run.pvd");
  write_file_atomically(dir / "curve.csv", synthetic_curve_csv(method, r.peak.force));
  r.curve_csv = "curve.csv";
  r.pvd = "vtk/run.pvd";
  if (!integration.empty()) {
    const bool converged = integration == "converged";
    r.integration = {.measured = true,
                     .measure = "synthetic",
                     .error = converged ? 0.005 : 0.05,
                     .bound = 0.01,
                     .converged = converged};
  }
  write_result(r, dir / "result.json");
}

}  // namespace cellbreak::compare::testing
