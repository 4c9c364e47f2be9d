#include "cellbreak/dem/sweep_order.hpp"

namespace cellbreak::dem {

int interleaved_position(int j, int n, int streams) {
  const int q = n / streams, rem = n % streams;
  const int long_part = rem * (q + 1);
  const int s = j < long_part ? j / (q + 1) : rem + (j - long_part) / q;
  const int i = j < long_part ? j % (q + 1) : (j - long_part) % q;
  return i * streams + s;
}

void place_for_sweep(std::span<const int> record_part, int parts, int streams,
                     std::vector<int>& position, std::vector<int>& part_end,
                     SweepOrderScratch& scratch) {
  std::vector<int>& size = scratch.size;
  size.assign(parts + 1, 0);
  for (const int p : record_part) ++size[p];
  scratch.begin.resize(parts + 1);
  int begin = 0;
  for (int p = 0; p <= parts; ++p) {
    scratch.begin[p] = begin;
    begin += size[p];
  }
  scratch.placed.assign(parts + 1, 0);
  position.resize(record_part.size());
  for (std::size_t r = 0; r < record_part.size(); ++r) {
    const int p = record_part[r];
    position[r] = scratch.begin[p] + interleaved_position(scratch.placed[p]++, size[p], streams);
  }
  part_end.resize(parts);
  for (int p = 0; p < parts; ++p) part_end[p] = scratch.begin[p] + size[p];
}

}  // namespace cellbreak::dem
