// `--dump-local-problem STEP`: the frictional/cohesive local problem of one step as a
// text file, so that another contact solver can be run on exactly the same problem.
// Format "cellbreak-dem-local-problem" version 4, documented in docs/dem.md: the bodies
// (inverse masses, free velocities), then one line per contact point in sweep order
// (bodies, law, frame, lever arms, diagonal Delassus block, free relative velocity, mu,
// caps, gap, warm start), the parts of the sweep, then the solution found (impulses and
// regimes). The global operator is W = H M^-1 H^T with H given by the frames and lever
// arms. Numbers in %.17g, so that reading a dump back gives the same doubles.
//
// `cellbreak dem --solve-local-problem FILE` reads a dump back (read_local_problem) and
// solves it with the same NLGS from the same warm start (solve_local_problem): the
// solution is then the dump's own solution block, bit for bit, and a solver change can be
// judged on identical problems.
#pragma once

#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"

namespace cellbreak::dem {

class Simulation;

// Call after the free velocities are set and before the warm start is applied.
void write_local_problem(std::ostream& out, int step, const Simulation& simulation,
                         std::span<const Interaction> records);
void write_local_solution(std::ostream& out, std::span<const Interaction> records,
                          const NlgsStats& stats);

// A dump read back: bodies with their free velocities in sweep-slot order (the bodies of part
// 0, of part 1, ..., then the rest, each group by dump index: the records' sa, sb; a, b are the
// dump's indices), records with their warm start, the sweep parts (independent, or the file is
// bad input), the NLGS settings, and the dump's solution.
struct LocalProblem {
  int step = 0;
  NlgsSettings nlgs;
  int n_bodies = 0;               // the dump's bodies
  std::vector<SweepBody> bodies;  // in sweep slots: those bodies and the empty slots between parts
  std::vector<Interaction> records;
  std::vector<int> part_end;
  struct Solution {
    double r_n = 0.0, r_t = 0.0;
    LocalRegime regime = LocalRegime::kStick;
  };
  std::vector<Solution> solution;  // empty when the dump has no solution block
  NlgsStats solution_stats;
};

// Throws InputError naming `source` and the line on anything malformed or non-finite.
LocalProblem read_local_problem(std::istream& in, const std::string& source);

// Applies the warm start to the free velocities, then runs the NLGS on the records in
// place (impulses and regimes in problem.records, velocities in problem.bodies).
NlgsStats solve_local_problem(LocalProblem& problem, SweepPool* pool = nullptr);

}  // namespace cellbreak::dem
