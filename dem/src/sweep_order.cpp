#include "cellbreak/dem/sweep_order.hpp"

namespace cellbreak::dem {

int interleaved_position(int j, int n, int streams) {
  const int q = n / streams, rem = n % streams;
  const int long_part = rem * (q + 1);
  const int s = j < long_part ? j / (q + 1) : rem + (j - long_part) / q;
  const int i = j < long_part ? j % (q + 1) : (j - long_part) % q;
  return i * streams + s;
}

void order_for_sweep(std::span<Interaction> unordered, std::span<const int> slot,
                     std::span<const int> part_of, int parts, int streams,
                     std::vector<Interaction>& records, std::vector<int>& part_end,
                     SweepOrderScratch& scratch) {
  std::vector<int>& size = scratch.size;
  size.assign(parts + 1, 0);
  for (Interaction& k : unordered) {
    k.sa = slot[k.a];
    k.sb = slot[k.b];
    const int pa = part_of[k.a], pb = part_of[k.b];
    k.part = pa == pb ? pa : parts;
    ++size[k.part];
  }
  scratch.begin.resize(parts + 1);
  int begin = 0;
  for (int p = 0; p <= parts; ++p) {
    scratch.begin[p] = begin;
    begin += size[p];
  }
  scratch.placed.assign(parts + 1, 0);
  records.resize(unordered.size());
  for (const Interaction& k : unordered) {
    const int j = scratch.placed[k.part]++;
    records[scratch.begin[k.part] + interleaved_position(j, size[k.part], streams)] = k;
  }
  part_end.resize(parts);
  for (int p = 0; p < parts; ++p) part_end[p] = scratch.begin[p] + size[p];
}

}  // namespace cellbreak::dem
