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

bool AdaptiveLoad::quiet(const StepReport& report, int bond_points_off_stick) const {
  (void)bond_points_off_stick;
  return report.regime_changes == 0 && report.broken_points_now == 0 && report.nlgs.converged &&
         report.nlgs.iterations <= quiet_iterations_;
}

bool AdaptiveLoad::accept(const StepReport& report, int bond_points_off_stick) {
  const bool is_quiet = quiet(report, bond_points_off_stick);
  if (coarse() && !is_quiet) {
    ++redone_;
    increment_ = fine_;
    quiet_streak_ = 0;
    return false;
  }
  coarse_steps_ += coarse();
  level_ += increment_;
  quiet_streak_ = is_quiet ? quiet_streak_ + 1 : 0;
  const double cap = bond_points_off_stick == 0 ? max_ : plastic_;
  if (!is_quiet) {
    increment_ = fine_;
  } else if (quiet_streak_ >= kGrowAfter) {
    increment_ = std::min(2.0 * increment_, cap);
  } else {
    increment_ = std::min(increment_, cap);
  }
  return true;
}

}  // namespace cellbreak::dem
