#include "step_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cellbreak::fem {

const std::array<std::string, kStepIndicatorCount>& step_indicator_names() {
  static const std::array<std::string, kStepIndicatorCount> names = {
      "force", "dissipation", "implex_error", "integration_defect"};
  return names;
}

StepTargets step_targets(int steps_to_peak, double diameter, double cn, double gc, double growth,
                         double reject, double implex_tolerance, double defect_target) {
  const double n = steps_to_peak;
  const double force_estimate = 0.5 * std::numbers::pi * diameter * cn;
  StepTargets t;
  t.target.force = force_estimate / n;
  t.target.dissipation = gc * diameter / n;
  t.target.implex_error = implex_tolerance * force_estimate / n;
  t.target.integration_defect = defect_target;
  t.growth = growth;
  t.reject = reject;
  return t;
}

StepDecision decide_step(const StepTargets& targets, const StepIndicators& indicators,
                         double increment, int rejects) {
  const std::array<double, kStepIndicatorCount> ratios = {
      std::abs(indicators.force) / targets.target.force,
      indicators.dissipation / targets.target.dissipation,
      targets.target.implex_error > 0.0 ? indicators.implex_error / targets.target.implex_error
                                        : 0.0,
      targets.target.integration_defect > 0.0
          ? indicators.integration_defect / targets.target.integration_defect
          : 0.0};
  StepDecision d;
  for (int i = 0; i < kStepIndicatorCount; ++i) {
    if (ratios[static_cast<std::size_t>(i)] > d.ratio) {
      d.ratio = ratios[static_cast<std::size_t>(i)];
      d.limiting = i;
    }
  }
  d.accept = d.ratio <= targets.reject || rejects >= targets.max_rejects;
  const double factor = d.ratio > 0.0 ? 1.0 / d.ratio : targets.growth;
  // On the grid 2^(k/8): the ratio is a difference of forces (relative noise ~n times the
  // solver's), so two runs that agree to the solver tolerance (cg-amg and MUMPS) would
  // otherwise step differently, and IMPL-EX's first-order error would part their paths.
  const int most = static_cast<int>(std::floor(8.0 * std::log2(targets.growth) + 1e-9));
  const int k = std::clamp(static_cast<int>(std::lround(8.0 * std::log2(factor))), -32, most);
  d.next_increment = increment * std::exp2(k / 8.0);
  return d;
}

}  // namespace cellbreak::fem
