// The load-step control of the Brazilian run (private to fem/, plain C++): after each
// converged step its indicators (force increment, dissipated energy, optionally IMPL-EX's
// error) are compared with targets set by --steps-to-peak; the worst ratio decides whether
// the step is kept and how large the next one is. The dissipation target scales with the
// interfaces (Gc d), not with the elastic response, so the number of steps to the peak does
// not grow with E/Cn (docs/fem.md "Platens and control").
#pragma once

#include <array>
#include <string>

namespace cellbreak::fem {

// What a step did: the change of the platen force (N/m), the dissipation (J/m) and IMPL-EX's
// length-weighted error (N/m).
struct StepIndicators {
  double force = 0.0;
  double dissipation = 0.0;
  double implex_error = 0.0;
  // The integration defect over the force (dimensionless) at a step that could be the peak,
  // 0 at the others (docs/fem.md "Integration error").
  double integration_defect = 0.0;
};

inline constexpr int kStepIndicatorCount = 4;
// Names of the indicators in StepIndicators order (result.json solver_statistics).
const std::array<std::string, kStepIndicatorCount>& step_indicator_names();

struct StepTargets {
  StepIndicators target;  // per step
  double growth = 2.0;    // largest growth of the increment from one step to the next
  double reject = 2.0;    // a step whose worst ratio exceeds this is redone smaller
  int max_rejects = 3;    // consecutive rejections, then the step is kept (a cascade)
};

// The targets for n steps to the peak: force F_estimate / n (F_estimate = π d Cn / 2, the
// force at σc = Cn), dissipation Gc d / n (the energy of one diametral crack), IMPL-EX error
// implex_tolerance F_estimate / n (0: not bounded, target 0), integration defect
// defect_target (0: not bounded).
StepTargets step_targets(int steps_to_peak, double diameter, double cn, double gc, double growth,
                         double reject, double implex_tolerance, double defect_target);

struct StepDecision {
  bool accept = true;
  double ratio = 0.0;  // worst indicator / target
  int limiting = -1;   // the indicator that gave it (-1: none above zero)
  double next_increment = 0.0;
};

// The decision on a converged step of control increment `increment`; `rejects` the
// consecutive rejections before it. The indicators are first order in the increment, so
// the next increment is increment / ratio, within [increment / 16, growth * increment],
// rounded to a factor 2^(k/8).
StepDecision decide_step(const StepTargets& targets, const StepIndicators& indicators,
                         double increment, int rejects);

}  // namespace cellbreak::fem
