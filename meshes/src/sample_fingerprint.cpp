#include "cellbreak/meshes/sample_fingerprint.hpp"

#include <bit>
#include <cstdint>

#include <fmt/format.h>

namespace cellbreak::meshes {

namespace {

class Fnv1a {
 public:
  void add(std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte) {
      hash_ ^= (word >> (8 * byte)) & 0xffu;
      hash_ *= 0x100000001b3ull;
    }
  }
  void add(double value) { add(std::bit_cast<std::uint64_t>(value)); }
  void add(int value) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(value))); }
  void add(const std::string& text) {
    add(static_cast<std::uint64_t>(text.size()));
    for (char c : text) add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace

std::string sample_fingerprint(const Sample& sample) {
  Fnv1a h;
  h.add(sample.diameter);
  h.add(static_cast<std::uint64_t>(sample.vertices.size()));
  for (const Vec2& v : sample.vertices) {
    h.add(v.x);
    h.add(v.y);
  }
  h.add(static_cast<std::uint64_t>(sample.cells.size()));
  for (const auto& cell : sample.cells) {
    h.add(static_cast<std::uint64_t>(cell.size()));
    for (int v : cell) h.add(v);
  }
  h.add(static_cast<std::uint64_t>(sample.bonds.size()));
  for (const Bond& b : sample.bonds) {
    h.add(b.cell_i);
    h.add(b.cell_j);
    h.add(b.v0);
    h.add(b.v1);
  }
  const Material& m = sample.material;
  h.add(m.law);
  for (double x : {m.cn, m.ct, m.gamma, m.mu, m.density, m.young, m.poisson}) h.add(x);
  return fmt::format("{:016x}", h.value());
}

}  // namespace cellbreak::meshes
