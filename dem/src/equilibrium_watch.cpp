#include "equilibrium_watch.hpp"

#include <algorithm>
#include <cmath>

namespace cellbreak::dem {

EquilibriumWatch::EquilibriumWatch(const meshes::Sample& sample, const BrazilianSettings& settings)
    : settings_(settings), cohesive_(sample.bonds.size(), 1) {}

bool EquilibriumWatch::in_equilibrium(const StepReport& report, double load) const {
  return std::abs(report.bottom_force - load) <= settings_.equilibrium_tolerance * load;
}

bool EquilibriumWatch::update_hold(bool failed) {
  // After failure (a loss reported here fails the run at once) nothing is held: the monitor
  // only counts the steps after failure.
  if (failed) {
    holding_ = false;
    return false;
  }
  if (holding_) {
    ++held_steps_;
    ++hold_length_;
    if (regained_run_ >= settings_.lost_equilibrium_steps) {
      holding_ = false;
      return false;
    }
    return hold_length_ >= settings_.hold_steps;
  }
  if (lost_run_ < settings_.lost_equilibrium_steps) return false;
  if (settings_.hold_steps == 0) return true;
  holding_ = true;
  hold_length_ = 0;
  regained_run_ = 0;
  ++holds_;
  return false;
}

meshes::StepVerdict EquilibriumWatch::observe(meshes::FailureMonitor& failure,
                                              const Simulation& sim, const StepReport& report,
                                              int step, double load, bool travelled) {
  const bool equilibrium = in_equilibrium(report, load);
  if (report.nlgs.converged) {
    lost_run_ = equilibrium ? 0 : lost_run_ + 1;
    regained_run_ = equilibrium ? regained_run_ + 1 : 0;
  }
  const bool lost = update_hold(failure.failed());
  for (std::size_t k = 0; k < cohesive_.size(); ++k) {
    cohesive_[k] = sim.bond_broken(static_cast<int>(k)) ? 0 : 1;
  }
  return failure.observe({.step = step,
                          .cohesive = &cohesive_,
                          .equilibrium_lost = lost || travelled,
                          .counts_for_strength = equilibrium,
                          // The force the sample carried: within the tolerance the applied force
                          // can run ahead of the reaction while a mechanism has started to flow
                          // (a plastic plateau), and Fc would then exceed the collapse load by up
                          // to the tolerance (docs/verification-ladder.md, the chord rung).
                          .strength_force = std::min(load, report.bottom_force),
                          .carried_force = report.bottom_force});
}

}  // namespace cellbreak::dem
