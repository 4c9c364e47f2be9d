// Force control of the platen with an adaptive load increment. The fine increment (the
// paper's 1e-4 Cn d per step by default) is used whenever a point changes regime. A step
// is quiet when no point changed regime, nothing broke and NLGS converged in a few
// iterations; after a quiet step the increment doubles, up to max_increment while every
// bond point sticks (rigid loading, exactly proportional: impulses scale with the load,
// bodies do not move) and up to plastic_increment while some bond points sit at a cap
// (plastic flow: the increment then sets the flow rate, and the strength is measured to be
// insensitive to it within 4x the fine increment, docs/dem.md); it grows only after a few
// quiet steps in a row. A coarse step that turns
// out not to be quiet is redone from the state before it with the fine increment (the
// caller snapshots and restores the Simulation), so every regime change, rupture and the
// approach to failure happen inside fine increments.
#pragma once

#include <cstdint>

#include "cellbreak/dem/simulation.hpp"

namespace cellbreak::dem {

class AdaptiveLoad {
 public:
  // Increments in N per step; max_increment >= fine_increment (equal: fixed increment).
  AdaptiveLoad(double fine_increment, double max_increment, double plastic_increment,
               int quiet_iterations);

  double increment() const { return increment_; }
  bool coarse() const { return increment_ > fine_; }
  // The force entering the next step (at t + theta h): level + theta * increment.
  double force_entering(double theta) const { return level_ + theta * increment_; }
  double level() const { return level_; }  // reached at the end of the last accepted step
  // The next step must use the fine increment (e.g. the step of a local-problem dump).
  void use_fine() { increment_ = fine_; }

  // Whether the step just taken shows rigid, proportional loading.
  bool quiet(const StepReport& report, int bond_points_off_stick) const;
  // After a step: false when a coarse step was not quiet (the caller restores the state
  // and redoes it; the increment is now the fine one). Otherwise advances the level and
  // picks the next increment.
  bool accept(const StepReport& report, int bond_points_off_stick);

  std::int64_t redone_steps() const { return redone_; }
  std::int64_t coarse_steps() const { return coarse_steps_; }

 private:
  double fine_, max_, plastic_;
  int quiet_iterations_;
  double increment_;
  double level_ = 0.0;
  std::int64_t redone_ = 0;
  std::int64_t coarse_steps_ = 0;
  int quiet_streak_ = 0;  // quiet steps in a row
  // Grow only after this many quiet steps in a row: in plastic flow points change regime
  // every few steps, and each coarse step that fails is a step done twice.
  static constexpr int kGrowAfter = 4;
};

}  // namespace cellbreak::dem
