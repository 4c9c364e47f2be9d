// The reference NLGS: the plain non-linear Gauss-Seidel that the fast solver (solve_nlgs,
// nlgs.hpp) is an optimised copy of, and the first thing to read of the DEM's solver. One part,
// no acceleration, one thread, the records in the order given, the bodies indexed by the
// records' slots (sa, sb). Each sweep visits every active record in turn: the relative velocity
// from the two bodies, the free relative velocity without the record's own impulse, the point's
// law (solve_local, interaction.hpp), the impulse change applied to both bodies at once. It
// stops when the quadratic-mean relative change of the impulses over one sweep is at most the
// tolerance, or at the iteration cap. On that configuration (acceleration none, no parts, the
// x86-64 baseline copy of the sweep) solve_nlgs gives the same bits; a test checks it.
#pragma once

#include <span>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"

namespace cellbreak::dem {

// Only settings.tolerance and settings.max_iterations are read.
NlgsStats solve_nlgs_reference(std::span<Interaction> records, std::span<SweepBody> bodies,
                               const NlgsSettings& settings);

}  // namespace cellbreak::dem
