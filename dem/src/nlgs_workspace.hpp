// Storage the NLGS keeps from one solve to the next (solve_nlgs, nlgs.hpp): the sweep's
// ownership, the mixing's history and its copies of the impulses and bodies, the conjugate
// sweeps' arrays; about 8 MB at N0 = 6 400. Allocated afresh at every step that mixed, that
// memory was zeroed and faulted in again whenever the allocator had handed it back to the
// system (docs/measurements.md, "Anderson mixing").
#pragma once

#include <vector>

#include "cellbreak/dem/anderson_mixing.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "sweep_ownership.hpp"

namespace cellbreak::dem {

struct NlgsWorkspace {
  AndersonMixer mixer{1, 0};
  SweepOwnership ownership;  // found once per solve by the sweep (SweepChunks)
  std::vector<SweepBody> base_bodies;
  std::vector<double> base_r, x, g;
  // The conjugate sweeps': per record the last sweep's change and the direction (two each, a
  // page left unused between two chunks' stretches), per body slot (one cache line each, so
  // that two parts never share one: docs/dem.md, Speed) the direction's velocity change and the
  // velocities noted before the sweep.
  std::vector<double> steps, direction;
  struct alignas(64) ConjugateBody {
    double direction[3];  // the direction's velocity change
    double noted[3];      // the velocities noted before the sweep
  };
  std::vector<ConjugateBody> conjugate_bodies;
};

}  // namespace cellbreak::dem
