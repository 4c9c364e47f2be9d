#include "cellbreak/meshes/failure_monitor.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::meshes {

namespace {

// Fragments smaller than this are not listed in result.json (single cells knocked out
// near the platens would otherwise fill it); the count still includes them.
constexpr double kListedFragmentFraction = 0.01;

}  // namespace

void validate_failure_settings(const FailureSettings& s, const std::string& source) {
  if (!(s.split_fraction > 0.0 && s.split_fraction <= 0.5)) {
    throw InputError(
        fmt::format("{}: split fraction must lie in (0, 0.5] (got {})", source, s.split_fraction));
  }
  if (s.steps_after_failure < 0) {
    throw InputError(fmt::format("{}: steps after failure must be >= 0 (got {})", source,
                                 s.steps_after_failure));
  }
}

FailureMonitor::FailureMonitor(const Sample& sample, const FailureSettings& settings)
    : settings_(settings), finder_(sample) {
  validate_failure_settings(settings, "failure settings");
}

StepVerdict FailureMonitor::observe(const StepObservation& o) {
  StepVerdict v;
  // Always updated, so that the frames after failure show the current fragments.
  if (o.cohesive != nullptr) finder_.update(*o.cohesive);
  if (failed()) {
    post_failure_max_ = std::max(post_failure_max_, o.carried_force);
    v.stop = o.step >= failure_step_ + settings_.steps_after_failure;
    return v;
  }
  const bool split = finder_.fragments_at_least(settings_.split_fraction) >= 2;
  if (split || o.equilibrium_lost) {
    criterion_ = split ? FailureCriterion::kSplit : FailureCriterion::kEquilibriumLost;
    failure_step_ = o.step;
    fragment_at_failure_ = finder_.fragment_of_cell();
    fragments_at_failure_ = static_cast<int>(finder_.fragments().size());
    for (const Fragment& f : finder_.fragments()) {
      const double fraction = f.area / finder_.total_area();
      if (fraction >= kListedFragmentFraction) fractions_at_failure_.push_back(fraction);
    }
    v.failed_now = true;
    v.stop = settings_.steps_after_failure == 0;
    return v;
  }
  if (o.counts_for_strength && (peak_step_ < 0 || o.strength_force > peak_force_)) {
    peak_force_ = o.strength_force;
    peak_step_ = o.step;
    v.new_peak = true;
  }
  return v;
}

void FailureMonitor::fill(PeakResult& peak) const {
  peak.found = failed();
  peak.criterion = criterion_;
  peak.failure_step = failure_step_;
  peak.post_failure_max_force = post_failure_max_;
  peak.fragment_count = fragments_at_failure_;
  peak.fragment_area_fractions = fractions_at_failure_;
  peak.split_fraction = settings_.split_fraction;
  peak.force = std::max(peak_force_, 0.0);
  peak.step = peak_step_;
}

}  // namespace cellbreak::meshes
