// Force control of the platen with an adaptive load increment. The fine increment (the
// paper's 1e-4 Cn d per step by default) is where every run starts and where it returns
// whenever a step is not calm. Two coarse regimes:
// - rigid loading (every bond point sticks, no point changed regime, NLGS converged in a
//   few iterations: impulses scale with the load and the bodies do not move): the increment
//   doubles up to max_increment;
// - plastic flow (some bond points at a cap): the increment doubles up to plastic_increment
//   while the steps are calm: nothing broke, NLGS converged and the bottom reaction equals
//   the applied force within the equilibrium tolerance. Regime changes are allowed there:
//   each step solves its regimes implicitly, and the strength is measured to be insensitive
//   to the increment within 4x the fine one (docs/dem.md); what the increment must not
//   blur is a rupture or the loss of equilibrium, so those are redone finely.
// A coarse step that breaks the rule of its regime (a point leaves stick inside a rigid
// increment; a rupture, an unconverged step or a step out of equilibrium inside a plastic
// one) is redone from the state before it with the fine increment (the caller snapshots
// and restores the Simulation), and the increment grows again only after a few calm steps
// in a row. So every rupture and the approach to failure happen inside fine increments.
#pragma once

#include <cstdint>

#include "cellbreak/dem/simulation.hpp"

namespace cellbreak::dem {

// What the controller needs to know about the step just taken.
struct LoadStepOutcome {
  StepReport report;
  int bond_points_off_stick = 0;  // yielding or at a cap in the step's solution
  bool in_equilibrium = true;     // bottom reaction = applied force within the tolerance
};

class AdaptiveLoad {
 public:
  // Increments in N per step; max_increment >= fine_increment (equal: fixed increment).
  AdaptiveLoad(double fine_increment, double max_increment, double plastic_increment,
               int quiet_iterations);

  double increment() const { return increment_; }
  bool coarse() const { return increment_ > fine_; }
  // The force entering the next step (at t + theta h): level + theta * increment.
  double force_entering(double theta) const {
    return holding_ ? level_ : level_ + theta * increment_;
  }
  double level() const { return level_; }  // reached at the end of the last accepted step
  // The next step must use the fine increment (e.g. the step of a local-problem dump).
  void use_fine() { increment_ = fine_; }
  // While held the load stays at its level (a step adds nothing), so that a contained flow
  // can settle at the load that started it (equilibrium_watch.hpp); released, loading resumes
  // with the fine increment.
  void hold(bool on) {
    if (on) increment_ = fine_;
    holding_ = on;
  }

  // Rigid, proportional loading: no regime change, nothing broke, NLGS converged in a few
  // iterations, and every bond point sticks.
  bool quiet(const LoadStepOutcome& step) const;
  // Calm plastic flow: nothing broke, NLGS converged, the step is in equilibrium.
  static bool calm(const LoadStepOutcome& step);
  // After a step: false when a coarse step broke the rule of its regime (the caller
  // restores the state and redoes it; the increment is now the fine one). Otherwise
  // advances the level and picks the next increment.
  bool accept(const LoadStepOutcome& step);

  std::int64_t redone_steps() const { return redone_; }
  std::int64_t coarse_steps() const { return coarse_steps_; }

 private:
  double fine_, max_, plastic_;
  int quiet_iterations_;
  double increment_;
  double level_ = 0.0;
  std::int64_t redone_ = 0;
  std::int64_t coarse_steps_ = 0;
  bool holding_ = false;
  int streak_ = 0;  // quiet (rigid) or calm (plastic) steps in a row
  // Grow only after this many such steps in a row, so that a redone step is followed by a
  // few fine ones before the increment grows again.
  static constexpr int kGrowAfter = 4;
};

}  // namespace cellbreak::dem
