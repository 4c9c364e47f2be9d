#include "sweep_ownership.hpp"

namespace cellbreak::dem {

namespace {

void assign_owners(std::span<const Interaction> records, std::span<const int> part_end,
                   std::size_t bodies, std::vector<int>& owner) {
  const int parts = static_cast<int>(part_end.size());
  owner.assign(bodies, parts + 1);
  int begin = 0;
  for (int p = 0; p < parts; ++p) {  // parts share no body: each marks its own
    for (int k = begin; k < part_end[p]; ++k) owner[records[k].sa] = owner[records[k].sb] = p;
    begin = part_end[p];
  }
  for (std::size_t k = static_cast<std::size_t>(begin); k < records.size(); ++k) {
    for (const int s : {records[k].sa, records[k].sb}) {
      if (owner[s] > parts) owner[s] = parts;
    }
  }
}

// The owned slots chunk by chunk (a counting sort on the owner); a slot no record touches
// (owner `chunks`) is in none: it never moves.
void list_owned(int chunks, SweepOwnership& o) {
  o.owned_end.assign(static_cast<std::size_t>(chunks) + 1, 0);
  for (const int c : o.owner) {
    if (c < chunks) ++o.owned_end[c + 1];
  }
  for (int c = 0; c < chunks; ++c) o.owned_end[c + 1] += o.owned_end[c];
  o.owned.resize(static_cast<std::size_t>(o.owned_end[chunks]));
  o.fill.assign(o.owned_end.begin(), o.owned_end.end() - 1);
  for (std::size_t slot = 0; slot < o.owner.size(); ++slot) {
    if (o.owner[slot] < chunks) o.owned[o.fill[o.owner[slot]]++] = static_cast<int>(slot);
  }
}

// The shared slots: count, then place.
void list_shared(std::span<const Interaction> records, std::span<const int> part_end,
                 SweepOwnership& o) {
  const int parts = static_cast<int>(part_end.size());
  o.shared.clear();
  o.shared_end.assign(static_cast<std::size_t>(parts) + 2, 0);
  if (parts < 2) return;
  const std::vector<int>& owner = o.owner;
  std::vector<char>& listed = o.listed;
  listed.assign(owner.size(), 0);
  std::vector<int>& at = o.fill;
  at.assign(static_cast<std::size_t>(parts) + 1, 0);
  const std::size_t tail = static_cast<std::size_t>(part_end.back());
  for (std::size_t k = tail; k < records.size(); ++k) {
    for (const int s : {records[k].sa, records[k].sb}) {
      if (owner[s] >= parts || listed[s]) continue;
      listed[s] = 1;
      ++at[owner[s]];
      ++at[parts];
    }
  }
  for (int c = 0; c <= parts; ++c) o.shared_end[c + 1] = o.shared_end[c] + at[c];
  o.shared.resize(static_cast<std::size_t>(o.shared_end[parts + 1]));
  at.assign(o.shared_end.begin(), o.shared_end.end() - 1);
  for (std::size_t k = tail; k < records.size(); ++k) {
    for (const int s : {records[k].sa, records[k].sb}) {
      if (!listed[s]) continue;
      listed[s] = 0;
      o.shared[at[owner[s]]++] = s;
      o.shared[at[parts]++] = s;
    }
  }
}

}  // namespace

void find_sweep_ownership(std::span<const Interaction> records, std::span<const int> part_end,
                          std::size_t bodies, SweepOwnership& out) {
  assign_owners(records, part_end, bodies, out.owner);
  list_owned(static_cast<int>(part_end.size()) + 1, out);
  list_shared(records, part_end, out);
}

}  // namespace cellbreak::dem
