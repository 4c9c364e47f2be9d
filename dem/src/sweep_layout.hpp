// Where each body sits in the sweep's own body array (SweepBody slots, nlgs.hpp), laid out in
// one place for the run (Simulation) and for a dump read back (local_problem_dump.cpp), so that
// a dump's threaded solve is timed as the run's: the bodies of part 0, then those of part 1, ...,
// then the rest (the platens and the cells only the tail touches), each group in the order
// given; with two parts or more each part's bodies are followed by a page of empty slots. A
// thread's bodies are then next to each other, and the hardware prefetcher, which runs a few
// lines ahead of a thread's stream through its bodies but stops at a page boundary, no longer
// takes the first bodies of the next part from the other core (docs/measurements.md, "a page
// between the parts"). No record touches an empty slot.
#pragma once

#include <span>
#include <vector>

#include "cellbreak/dem/nlgs.hpp"

namespace cellbreak::dem {

// Empty slots after each part's bodies when the sweep has two parts or more: a page of them
// (each body is one cache line).
inline constexpr int kPartSlotGap = 4096 / sizeof(SweepBody);

struct SweepLayout {
  std::vector<int> slot;  // per body: its slot in the sweep array
  int slots = 0;          // the array's size, the empty slots included
};

// `order`: every body once, in the order each group keeps; `part_of`: per body, its part, or
// `parts` for the rest.
inline SweepLayout lay_out_sweep_bodies(std::span<const int> order, std::span<const int> part_of,
                                        int parts) {
  SweepLayout layout;
  layout.slot.assign(part_of.size(), 0);
  int next = 0;
  for (int q = 0; q <= parts; ++q) {
    for (const int body : order) {
      if (part_of[body] == q) layout.slot[body] = next++;
    }
    if (q < parts && parts > 1) next += kPartSlotGap;
  }
  layout.slots = next;
  return layout;
}

}  // namespace cellbreak::dem
