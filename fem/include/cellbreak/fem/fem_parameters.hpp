// Settings of a cohesive-zone FEM run (cellbreak fem): discretisation (refine, degree), the
// penalty factor alpha of K = alpha E / dcl, the law's regularisation (drop, viscosity), the
// load control and the Newton / linear-solver settings. Every field is recorded in
// result.json (to_json); validate() throws InputError naming the bad option.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace cellbreak::fem {

struct FemParameters {
  int refine = 0;       // global bisections of the quad mesh
  int degree = 1;       // FE_Q(p), p = 1 or 2
  double alpha = 50.0;  // K = alpha E / dcl, dcl = sqrt(disk area / cells)
  // "elastic" (every grain a plane-stress continuum) or "rigid" (every grain's displacement a
  // rigid motion: the E/Cn -> infinity member of the model; docs/fem.md "Rigid grains").
  std::string grains = "elastic";
  // Rigid grains: "reduced" (the terms assembled on the grains' unknowns) or "projected" (in
  // the full dof space, then projected: the reference the reduced path is tested against).
  std::string rigid_assembly = "reduced";
  // Interface penalty K, Pa/m; 0: the default, alpha E / dcl for elastic grains and
  // 1e4 Cn^2 / Gc for rigid grains (the opening at the cap Cn/K is 1e-4 delta_c).
  double interface_stiffness = 0.0;
  double drop_fraction = 0.3;    // dissipation of the linear drop, in units of Gc / 2
  double viscosity = 0.0;        // Gao-Bower viscous traction viscosity * K * (jump increment)
  std::string solver = "mumps";  // "mumps" (direct) or "cg-amg" (CG + BoomerAMG)
  // "implex" (interface law extrapolated within a step, implicit update on commit),
  // "implex-corrected" (IMPL-EX Newton as predictor, then Newton on the implicit return
  // mapping from its converged state: the committed equilibrium is the implicit one) or
  // "implicit" (backward-Euler return mapping inside Newton from the step's start).
  std::string integration = "implex";
  // Weights of the interface points: "lobatto" (the Gauss-Lobatto rule of every face: a
  // cohesive zone along the whole edge) or "bond-ends" (the DEM's bond: lc/2 at each end of
  // the shared edge, nothing inside; docs/fem.md "Interface points").
  std::string interface_points = "lobatto";
  // implex-corrected: Newton iterations of the implicit corrector before the step is cut.
  int corrector_iterations = 8;
  // "on": keep the tangent and its factorisation (or AMG hierarchy) while no interface or
  // platen point changed its tangent, update only the changed terms; "off": assemble and
  // factor at every Newton iteration (for comparison). Same results either way.
  std::string reuse_factorization = "on";
  // Load-step control (docs/fem.md "Platens and control"): the resolution n sets the targets
  // per step (force F_estimate/n, dissipation Gc d/n, and with implex_tolerance t an
  // IMPL-EX error t F_estimate/n); the increment grows by at most step_growth per step,
  // and a step whose worst indicator exceeds step_reject times its target is redone
  // smaller.
  int steps_to_peak = 320;
  double step_growth = 2.0;
  double step_reject = 2.0;
  double implex_tolerance = 0.0;  // IMPL-EX error target, in units of F_estimate/n (0: none)
  // The bound on the run's integration error (docs/fem.md "Integration error"): the largest
  // defect of the law's integration up to the peak, relative to the force; above it the run
  // says so (stderr, result.json "integration") and a campaign leaves it out of its verdict.
  double integration_bound = 0.01;
  // The step control on the integration defect (docs/fem.md "Integration error"): "on" redoes
  // smaller a step that could be the peak (force + defect >= the largest force so far) whose
  // defect exceeds half the bound times its force, "off" does not; "auto" is on with rigid
  // grains and implex-corrected (whose defect is then only the points in the drop) and off
  // otherwise: with elastic grains part of the defect does not fall with the step (measured:
  // docs/fem.md "Integration error") and the run spends its budget before the peak.
  std::string integration_control = "auto";
  // With the control on: the run stops ("integration-stalled") after this many candidate
  // peaks in a row kept over the bound (none counts for Fc, and a smaller step did not bring
  // the defect down): the integration cannot follow the mechanism, and the largest counted
  // force is a lower bound (docs/fem.md "Integration error").
  int stall_steps = 200;
  int max_steps = 3000;            // load-step budget
  int max_cuts = 12;               // successive step halvings before giving up
  int max_newton = 25;             // Newton iterations per attempt
  double newton_tolerance = 1e-9;  // residual norm / (Cn d)
  // Failure (meshes/failure_monitor.hpp): equilibrium is lost once the reaction fell below
  // stop_fraction of its maximum; the disk has split once two cohesive fragments hold at
  // least split_fraction of its area each. The run stops steps_after_failure steps later.
  double stop_fraction = 0.5;
  double split_fraction = 0.1;
  int steps_after_failure = 20;
  int output_every = 40;  // VTK output every this many load steps (0: peak and end only)
};

void validate(const FemParameters& parameters);  // throws InputError
// Whether the step control bounds the integration defect ("auto" resolved).
bool integration_control_on(const FemParameters& parameters);
nlohmann::json to_json(const FemParameters& parameters);

}  // namespace cellbreak::fem
