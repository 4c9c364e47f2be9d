// The order in which the NLGS sweeps the step's records. Each record gets its two bodies'
// sweep slots and its part (the part of both bodies when they share one, else the tail);
// the records are grouped by part (parts 0 .. P-1, then the tail), and within each group the
// build order is cut into S consecutive runs taken in turn: element i of run r goes to
// position i S + r (runs of q + 1 records first, the n mod S of them, then runs of q).
// Consecutive records of the build order share bodies (the two points of a bond, the bonds
// of a cell), so each local solve would wait for the last one's impulse; records of distant
// runs rarely share one, and the processor overlaps their solves (docs/dem.md, "Sweep
// order"). S = 1 keeps the build order within each part.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "cellbreak/dem/interaction.hpp"

namespace cellbreak::dem {

// Reusable storage of place_for_sweep, so that a step allocates nothing once warm.
struct SweepOrderScratch {
  std::vector<int> placed, begin, size;
};

// Position of element j (of n) of the build order once S runs are taken in turn.
int interleaved_position(int j, int n, int streams);

// The part of a record whose bodies are in parts pa and pb: theirs when they share one,
// else the tail (`parts`).
inline int record_part(int pa, int pb, int parts) {
  return pa == pb ? pa : parts;
}

// Where chunk c of the records in sweep order starts and ends (n records in all): part c for
// c < P, the tail for c = P, with `part_end` the ends of the P parts (place_for_sweep).
inline std::size_t chunk_begin(std::span<const int> part_end, int c) {
  return c == 0 ? 0 : static_cast<std::size_t>(part_end[static_cast<std::size_t>(c) - 1]);
}
inline std::size_t chunk_end(std::span<const int> part_end, int c, std::size_t n) {
  return static_cast<std::size_t>(c) < part_end.size()
             ? static_cast<std::size_t>(part_end[static_cast<std::size_t>(c)])
             : n;
}

// `record_part`: the part of each record in build order. Writes `position`, where each
// record goes in the sweep order, and `part_end`, the ends of the P parts (the tail runs
// from the last end to the end). The records are then built in place: a step writes each
// one once, where copying them into order cost a pass over all of them (docs/dem.md,
// "Sweep order").
void place_for_sweep(std::span<const int> record_part, int parts, int streams,
                     std::vector<int>& position, std::vector<int>& part_end,
                     SweepOrderScratch& scratch);

}  // namespace cellbreak::dem
