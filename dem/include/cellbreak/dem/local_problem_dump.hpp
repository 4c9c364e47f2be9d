// `--dump-local-problem STEP`: the frictional/cohesive local problem of one step as a
// text file, so that another contact solver can be run on exactly the same problem.
// Format "cellbreak-dem-local-problem" version 1, documented in docs/dem.md: the bodies
// (inverse masses, free velocities), then one line per contact point (bodies, law, frame,
// lever arms, diagonal Delassus block, free relative velocity, mu, caps, gap, warm
// start), then the solution found (impulses and regimes). The global operator is
// W = H M^-1 H^T with H given by the frames and lever arms. Numbers in %.17g.
#pragma once

#include <ostream>
#include <span>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"

namespace cellbreak::dem {

class Simulation;

// Call after the free velocities are set and before the warm start is applied.
void write_local_problem(std::ostream& out, int step, const Simulation& simulation,
                         std::span<const Interaction> records);
void write_local_solution(std::ostream& out, std::span<const Interaction> records,
                          const NlgsStats& stats);

}  // namespace cellbreak::dem
