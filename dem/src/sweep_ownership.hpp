// Who moves which body in one solve's sweep (nlgs.hpp): the sweep's chunks are its independent
// parts, then the serial tail; each body slot has one owner, the chunk that moves or restores
// it, and a chunk fetches before its sweep the bodies it shares with another (sweep_chunks.hpp).
// Found once per solve, from the records, the parts' ends and the body count, by
// find_sweep_ownership; the sweep (SweepChunks), the conjugate sweeps and the Anderson mixing
// all read this one result. Where the bodies sit in the array is sweep_layout.hpp.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "cellbreak/dem/interaction.hpp"

namespace cellbreak::dem {

struct SweepOwnership {
  // Per body slot: the part whose records touch it, parts (the tail) for a body only tail
  // records touch (the platens, cells at a strip's edge), or parts + 1 for a slot no record
  // touches (an empty slot between two parts' bodies, a body in contact with nothing): what no
  // record touches, the NLGS never changes. Parts share no body, so each body has one owner.
  std::vector<int> owner;
  // owned[owned_end[c] .. owned_end[c + 1]): the slots chunk c owns, in slot order.
  std::vector<int> owned, owned_end;
  // shared[shared_end[c] .. shared_end[c + 1]): the slots chunk c shares with another (the
  // tail's with the parts), each list in the order the tail's records first touch them, the
  // tail's list last; all empty with fewer than two parts.
  std::vector<int> shared, shared_end;
  // Scratch of find_sweep_ownership, kept so that a solve of the same size allocates nothing.
  std::vector<int> fill;
  std::vector<char> listed;
};

// All of `out` for `records` (in the sweep's order), the parts' ends `part_end` (the records
// from part_end.back(), 0 when empty, to the end are the tail) and `bodies` body slots.
void find_sweep_ownership(std::span<const Interaction> records, std::span<const int> part_end,
                          std::size_t bodies, SweepOwnership& out);

}  // namespace cellbreak::dem
