// The DEM's side of the failure criterion, the equilibrium watch and the hold as one unit: a
// step is in equilibrium when the bottom reaction equals the applied force within the
// tolerance. After lost_equilibrium_steps consecutive converged steps out of it (an unconverged
// step's reaction is not trusted either way: it neither starts nor ends such a run) the load is
// held: if as many converged steps in a row regain equilibrium within hold_steps, the flow was
// contained and loading resumes; otherwise (or when the platen has travelled its limit)
// equilibrium is lost for good. Without the hold a local mechanism that locks again after a few
// hundred steps ends the run as if the disk had collapsed (docs/dem.md, "Peak, failure and
// stop"). The run asks holding() before each step (the load adds no increment while it holds)
// and feeds observe() after each accepted one, which feeds the FailureMonitor.
#pragma once

#include <cstdint>
#include <vector>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

class EquilibriumWatch {
 public:
  // `settings` is kept by reference.
  EquilibriumWatch(const meshes::Sample& sample, const BrazilianSettings& settings);

  // The bottom reaction equals the applied force `load` within the tolerance.
  bool in_equilibrium(const StepReport& report, double load) const;
  // The load is held this step: no increment.
  bool holding() const { return holding_; }
  std::int64_t holds() const { return holds_; }
  std::int64_t held_steps() const { return held_steps_; }

  // One accepted step: updates the runs in and out of equilibrium and the hold, then the
  // failure monitor's verdict (a loss of equilibrium for good, or `travelled`, fails the run).
  meshes::StepVerdict observe(meshes::FailureMonitor& failure, const Simulation& sim,
                              const StepReport& report, int step, double load, bool travelled);

 private:
  // Whether this step loses equilibrium for good (the hold updated).
  bool update_hold(bool failed);

  const BrazilianSettings& settings_;
  std::vector<char> cohesive_;
  int lost_run_ = 0;      // consecutive converged steps out of equilibrium
  int regained_run_ = 0;  // consecutive converged steps in equilibrium
  bool holding_ = false;
  int hold_length_ = 0;  // steps of the current hold
  std::int64_t holds_ = 0;
  std::int64_t held_steps_ = 0;
};

}  // namespace cellbreak::dem
