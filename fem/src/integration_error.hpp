// The integration's own error of a Brazilian run (private to fem/, plain C++): per kept load
// step, the traction the equilibrium used against the one the implicit law gives at the
// converged jump (InterfaceStepMeasure::integration_defect, _work), gathered up to the peak
// into one figure against a bound (docs/fem.md "Integration error"). IMPL-EX has it at every
// step where a point yields; the corrector only where it leaves points on IMPL-EX (the drop,
// rupture, friction) or keeps a step on the predictor; the implicit integration has none.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace cellbreak::fem {

// One kept load step.
struct StepIntegrationError {
  double defect = 0.0;       // N/m: integral of |T_used - T_law| over the interfaces
  double work = 0.0;         // J/m: work of T_used - T_law over the step's jump increments
  double force = 0.0;        // N/m: the platen force at the end of the step
  double platen_work = 0.0;  // J/m: the platen work done in the step
  // False for a step kept over the defect bound before failure (the control on the defect
  // kept it after its rejections): its force is not a candidate for Fc.
  bool counted_for_strength = true;
};

// Three estimates of the relative error of Fc, and the run's figure, the largest one:
// - peak_defect: the defect of the peak step over its force. Fc is the platen force of that
//   step, in equilibrium with T_used; the tractions the law gives in the same state differ
//   by D = integral |T_used - T_law|, which can move the load of any mechanism whose jumps
//   are at most the platen's displacement by at most D (virtual work);
// - work_fraction: the work of T_used - T_law over the path to the peak over the platen work
//   to the peak, |.|: the share of the work that the law neither stores nor dissipates, i.e.
//   how far the state that carries Fc drifted from the law's path;
// - not_counted_excess: over the steps not counted for Fc, the largest 1 - Fc / (F - D), 0 if
//   no F - D is above Fc: by the same virtual-work argument such a step shows a load above
//   Fc only by what its force exceeds Fc once its defect is taken off, and this is the share
//   of that load which Fc misses (1 when no step counted: Fc = 0).
struct IntegrationSummary {
  double error = 0.0;  // max(peak_defect, |work_fraction|, not_counted_excess)
  double bound = 0.0;
  bool converged = true;  // error <= bound
  double peak_defect = 0.0;
  double work_fraction = 0.0;  // signed: > 0, the load did more work than the law took
  double not_counted_excess = 0.0;
  int steps_not_counted = 0;
  // Information: the largest step defect over its force up to the peak, and its step.
  double largest_step_defect = 0.0;
  int largest_step = -1;
};

// steps[s] is load step s (0 and 1, the start and the elastic probe, carry nothing); the
// defects and works are taken over the steps 2 .. peak_step, the steps not counted over all.
IntegrationSummary summarise_integration(const std::vector<StepIntegrationError>& steps,
                                         int peak_step, double bound);

nlohmann::json to_json(const IntegrationSummary& summary);

}  // namespace cellbreak::fem
