#include "cellbreak/fem/fem_parameters.hpp"

#include <cmath>
#include <string>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::fem {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw InputError("fem: " + message);
}

}  // namespace

void validate(const FemParameters& p) {
  require(p.refine >= 0 && p.refine <= 6,
          "--refine must be in [0, 6], got " + std::to_string(p.refine));
  require(p.degree == 1 || p.degree == 2,
          "--degree must be 1 or 2, got " + std::to_string(p.degree));
  require(std::isfinite(p.alpha) && p.alpha >= 1.0, "--alpha must be >= 1");
  require(p.grains == "elastic" || p.grains == "rigid",
          "--grains must be elastic or rigid, got '" + p.grains + "'");
  require(p.rigid_assembly == "reduced" || p.rigid_assembly == "projected",
          "--rigid-assembly must be reduced or projected, got '" + p.rigid_assembly + "'");
  require(std::isfinite(p.interface_stiffness) && p.interface_stiffness >= 0.0 &&
              p.interface_stiffness <= 1e30,
          "--interface-stiffness must be in [0, 1e30] Pa/m (0: the default)");
  require(std::isfinite(p.drop_fraction) && p.drop_fraction >= 0.0 && p.drop_fraction <= 1.0,
          "--drop must be in [0, 1]");
  require(std::isfinite(p.viscosity) && p.viscosity >= 0.0, "--viscosity must be >= 0");
  require(p.solver == "mumps" || p.solver == "cg-amg",
          "--solver must be mumps or cg-amg, got '" + p.solver + "'");
  require(
      p.integration == "implex" || p.integration == "implex-corrected" ||
          p.integration == "implicit",
      "--integration must be implex, implex-corrected or implicit, got '" + p.integration + "'");
  require(p.interface_points == "lobatto" || p.interface_points == "bond-ends",
          "--interface-points must be lobatto or bond-ends, got '" + p.interface_points + "'");
  require(p.corrector_iterations >= 1 && p.corrector_iterations <= 100,
          "--corrector-iterations must be in [1, 100]");
  require(p.reuse_factorization == "on" || p.reuse_factorization == "off",
          "--reuse-factorization must be on or off, got '" + p.reuse_factorization + "'");
  require(p.steps_to_peak >= 2, "--steps-to-peak must be >= 2");
  require(std::isfinite(p.step_growth) && p.step_growth >= 1.0 && p.step_growth <= 10.0,
          "--step-growth must be in [1, 10]");
  require(std::isfinite(p.step_reject) && p.step_reject >= 1.0 && p.step_reject <= 100.0,
          "--step-reject must be in [1, 100]");
  require(
      std::isfinite(p.implex_tolerance) && p.implex_tolerance >= 0.0 && p.implex_tolerance <= 1e6,
      "--implex-tolerance must be in [0, 1e6]");
  require(
      std::isfinite(p.integration_bound) && p.integration_bound > 0.0 && p.integration_bound <= 1e6,
      "--integration-bound must be in (0, 1e6]");
  require(p.integration_control == "auto" || p.integration_control == "on" ||
              p.integration_control == "off",
          "--integration-control must be auto, on or off, got '" + p.integration_control + "'");
  require(p.max_steps >= 1, "--max-steps must be >= 1");
  require(p.stall_steps >= 1, "--stall-steps must be >= 1");
  require(p.max_cuts >= 0 && p.max_cuts <= 40, "--max-cuts must be in [0, 40]");
  require(p.max_newton >= 1, "--max-newton must be >= 1");
  // The residual is assembled on a grid of 2^-44 Cn d (partition-independent sums): a
  // tolerance much below 1e-11 could not be met.
  require(std::isfinite(p.newton_tolerance) && p.newton_tolerance >= 1e-11,
          "--newton-tolerance must be >= 1e-11");
  require(std::isfinite(p.stop_fraction) && p.stop_fraction > 0.0 && p.stop_fraction < 1.0,
          "--stop-fraction must be in (0, 1)");
  require(std::isfinite(p.split_fraction) && p.split_fraction > 0.0 && p.split_fraction <= 0.5,
          "--split-fraction must be in (0, 0.5]");
  require(p.steps_after_failure >= 0, "--steps-after-failure must be >= 0");
  require(p.output_every >= 0, "--output-every must be >= 0");
}

bool integration_control_on(const FemParameters& p) {
  if (p.integration_control == "auto")
    return p.grains == "rigid" && p.integration == "implex-corrected";
  return p.integration_control == "on";
}

nlohmann::json to_json(const FemParameters& p) {
  return nlohmann::json{
      {"refine", p.refine},
      {"degree", p.degree},
      {"alpha", p.alpha},
      {"grains", p.grains},
      {"rigid_assembly", p.rigid_assembly},
      {"interface_stiffness_setting", p.interface_stiffness},
      {"drop_fraction", p.drop_fraction},
      {"viscosity", p.viscosity},
      {"solver", p.solver},
      {"integration", p.integration},
      {"interface_points", p.interface_points},
      {"corrector_iterations", p.corrector_iterations},
      {"reuse_factorization", p.reuse_factorization},
      {"steps_to_peak", p.steps_to_peak},
      {"step_growth", p.step_growth},
      {"step_reject", p.step_reject},
      {"implex_tolerance", p.implex_tolerance},
      {"integration_bound", p.integration_bound},
      {"integration_control", integration_control_on(p) ? "on" : "off"},
      {"max_steps", p.max_steps},
      {"stall_steps", p.stall_steps},
      {"max_cuts", p.max_cuts},
      {"max_newton", p.max_newton},
      {"newton_tolerance", p.newton_tolerance},
      {"stop_fraction", p.stop_fraction},
      {"split_fraction", p.split_fraction},
      {"steps_after_failure", p.steps_after_failure},
      {"output_every", p.output_every},
      {"control", "lateral expansion of the horizontal diameter"},
      {"interface_quadrature",
       p.interface_points == "lobatto" ? "Gauss-Lobatto" : "the bond's two ends, lc/2 each"},
      {"bulk", p.grains == "rigid" ? "rigid grains (three rigid-motion unknowns per grain)"
                                   : "linear elastic, plane stress"}};
}

}  // namespace cellbreak::fem
