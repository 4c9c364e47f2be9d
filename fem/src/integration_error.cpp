#include "integration_error.hpp"

#include <algorithm>
#include <cmath>

namespace cellbreak::fem {

namespace {

// A step that carries no load has no force to compare with (before the peak there is none
// after the probe).
double relative_defect(const StepIntegrationError& e) {
  return e.force > 0.0 ? e.defect / e.force : 0.0;
}

}  // namespace

IntegrationSummary summarise_integration(const std::vector<StepIntegrationError>& steps,
                                         int peak_step, double bound) {
  IntegrationSummary s;
  s.bound = bound;
  const std::size_t last =
      std::min(steps.size(), static_cast<std::size_t>(std::max(peak_step, 0)) + 1);
  double work = 0.0, platen_work = 0.0;
  for (std::size_t k = 2; k < last; ++k) {
    const double relative = relative_defect(steps[k]);
    if (relative > s.largest_step_defect) {
      s.largest_step_defect = relative;
      s.largest_step = static_cast<int>(k);
    }
    work += steps[k].work;
    platen_work += steps[k].platen_work;
  }
  if (peak_step >= 2 && static_cast<std::size_t>(peak_step) < steps.size())
    s.peak_defect = relative_defect(steps[static_cast<std::size_t>(peak_step)]);
  s.work_fraction = platen_work > 0.0 ? work / platen_work : 0.0;
  const double fc = peak_step >= 0 && static_cast<std::size_t>(peak_step) < steps.size()
                        ? steps[static_cast<std::size_t>(peak_step)].force
                        : 0.0;
  for (std::size_t k = 2; k < steps.size(); ++k) {
    if (steps[k].counted_for_strength) continue;
    ++s.steps_not_counted;
    const double shown = steps[k].force - steps[k].defect;
    if (shown > fc) s.not_counted_excess = std::max(s.not_counted_excess, 1.0 - fc / shown);
  }
  s.error = std::max({s.peak_defect, std::abs(s.work_fraction), s.not_counted_excess});
  s.converged = s.error <= bound;
  return s;
}

nlohmann::json to_json(const IntegrationSummary& s) {
  return nlohmann::json{{"error", s.error},
                        {"bound", s.bound},
                        {"converged", s.converged},
                        {"peak_defect", s.peak_defect},
                        {"work_fraction", s.work_fraction},
                        {"steps_not_counted", s.steps_not_counted},
                        {"not_counted_excess", s.not_counted_excess},
                        {"largest_step_defect", s.largest_step_defect},
                        {"largest_step", s.largest_step}};
}

}  // namespace cellbreak::fem
