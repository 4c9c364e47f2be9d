// The failure criterion shared by both methods. A run has failed at the first step where
//   - split: the cohesive graph (intact + yielding bonds) holds at least two fragments of at
//     least `split_fraction` of the disk area each, or
//   - equilibrium-lost: the method's own test of a *sustained* loss of equilibrium fires
//     (DEM: the reaction short of the applied force over consecutive converged steps; FEM:
//     the reaction below a fraction of its maximum).
// Fc is the largest force of the steps before the failure step; what the structure carries
// afterwards (split halves jammed between the platens) is kept apart as the post-failure
// maximum and is never the strength. The run stops `steps_after_failure` steps after failure.
// Both methods feed one FailureMonitor per run, one observation per step.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/meshes/fragments.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct FailureSettings {
  double split_fraction = 0.1;  // in (0, 0.5]: two fragments of at least this area fraction
  int steps_after_failure = 0;  // steps run after failure so that the crack pattern shows
};

// Throws InputError naming `source` and the field when a setting is out of range.
void validate_failure_settings(const FailureSettings& settings, const std::string& source);

// What a method knows about one finished step.
struct StepObservation {
  int step = 0;
  const std::vector<char>* cohesive = nullptr;  // per bond (sample order): still holds
  bool equilibrium_lost = false;     // the method's sustained-loss test fired at this step
  bool counts_for_strength = false;  // the step's strength_force may be Fc (DEM: in equilibrium)
  double strength_force = 0.0;       // DEM: min(applied, bottom reaction); FEM: reaction, N
  double carried_force = 0.0;        // the reaction the structure carries now, N
};

struct StepVerdict {
  bool new_peak = false;    // before failure, strength_force is the new Fc: keep this state
  bool failed_now = false;  // this step is the failure step
  bool stop = false;        // steps_after_failure steps have been run after failure
};

class FailureMonitor {
 public:
  FailureMonitor(const Sample& sample, const FailureSettings& settings);

  StepVerdict observe(const StepObservation& observation);

  bool failed() const { return criterion_ != FailureCriterion::kNone; }
  FailureCriterion criterion() const { return criterion_; }
  int failure_step() const { return failure_step_; }
  double peak_force() const { return peak_force_; }  // Fc (a lower bound when !failed())
  int peak_step() const { return peak_step_; }
  double post_failure_max_force() const { return post_failure_max_; }
  // Fragments of the last observed step (at failure, if the caller asks at that step).
  const FragmentFinder& fragments() const { return finder_; }
  // Fragment id of every cell at the failure step (empty before failure).
  const std::vector<int>& fragment_of_cell_at_failure() const { return fragment_at_failure_; }
  const FailureSettings& settings() const { return settings_; }

  // Fills peak.{found, criterion, failure_step, post_failure_max_force, fragment_*,
  // split_fraction, force, step} (not the stresses nor the time: the method knows those).
  void fill(PeakResult& peak) const;

 private:
  FailureSettings settings_;
  FragmentFinder finder_;
  FailureCriterion criterion_ = FailureCriterion::kNone;
  int failure_step_ = -1;
  double peak_force_ = 0.0;
  int peak_step_ = -1;
  double post_failure_max_ = 0.0;
  std::vector<int> fragment_at_failure_;
  std::vector<double> fractions_at_failure_;
  int fragments_at_failure_ = 0;
};

}  // namespace cellbreak::meshes
