#include "cellbreak/dem/adaptive_load.hpp"

#include <algorithm>

namespace cellbreak::dem {

AdaptiveLoad::AdaptiveLoad(double fine_increment, double max_increment, double plastic_increment,
                           int quiet_iterations)
    : fine_(fine_increment),
      max_(std::max(fine_increment, max_increment)),
      plastic_(std::clamp(plastic_increment, fine_increment, max_)),
      quiet_iterations_(quiet_iterations),
      increment_(fine_increment) {}

bool AdaptiveLoad::quiet(const LoadStepOutcome& step) const {
  const StepReport& r = step.report;
  return step.bond_points_off_stick == 0 && r.regime_changes == 0 && r.broken_points_now == 0 &&
         r.nlgs.converged && r.nlgs.iterations <= quiet_iterations_ && step.in_equilibrium;
}

bool AdaptiveLoad::calm(const LoadStepOutcome& step) {
  const StepReport& r = step.report;
  return r.broken_points_now == 0 && r.nlgs.converged && step.in_equilibrium;
}

bool AdaptiveLoad::accept(const LoadStepOutcome& step) {
  if (holding_) {
    streak_ = 0;
    return true;
  }
  const bool is_quiet = quiet(step);
  const bool is_calm = calm(step);
  // A rigid increment (above the plastic cap) is only valid for rigid loading; a plastic
  // one for calm flow.
  const bool valid = increment_ > plastic_ ? is_quiet : is_calm;
  if (coarse() && !valid) {
    ++redone_;
    increment_ = fine_;
    streak_ = 0;
    return false;
  }
  coarse_steps_ += coarse();
  level_ += increment_;
  streak_ = is_calm ? streak_ + 1 : 0;
  const double cap = is_quiet ? max_ : plastic_;
  if (streak_ == 0) {
    increment_ = fine_;
  } else if (streak_ >= kGrowAfter) {
    increment_ = std::min(2.0 * increment_, cap);
  } else {
    increment_ = std::min(increment_, cap);
  }
  return true;
}

}  // namespace cellbreak::dem
