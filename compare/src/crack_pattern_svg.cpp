#include "cellbreak/compare/crack_pattern_svg.hpp"

#include <fmt/format.h>

namespace cellbreak::compare {

std::string crack_pattern_svg(const meshes::Sample& sample,
                              const std::vector<meshes::BondStateKind>& bond_states, int size_px) {
  const double r = 0.5 * sample.diameter;
  const double scale = 0.5 * size_px / (1.04 * r);
  const auto px = [&](meshes::Vec2 p) {
    return fmt::format("{:.2f},{:.2f}", 0.5 * size_px + scale * p.x, 0.5 * size_px - scale * p.y);
  };
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"crack\" width=\"{0}\" height=\"{0}\" "
      "viewBox=\"0 0 {0} {0}\">",
      size_px);
  svg += "<g fill=\"#f4f1ea\" stroke=\"#9a9a9a\" stroke-width=\"0.4\">";
  for (const auto& cell : sample.cells) {
    svg += "<polygon points=\"";
    for (int v : cell) svg += px(sample.vertices[v]) + " ";
    svg += "\"/>";
  }
  svg += "</g><g stroke-linecap=\"round\">";
  const std::size_t n = std::min(bond_states.size(), sample.bonds.size());
  for (std::size_t b = 0; b < n; ++b) {
    const auto state = bond_states[b];
    if (state == meshes::BondStateKind::kIntact) continue;
    const auto& bond = sample.bonds[b];
    const bool broken = state == meshes::BondStateKind::kBroken;
    const auto p0 = px(sample.vertices[bond.v0]), p1 = px(sample.vertices[bond.v1]);
    const auto comma0 = p0.find(','), comma1 = p1.find(',');
    svg += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
        p0.substr(0, comma0), p0.substr(comma0 + 1), p1.substr(0, comma1), p1.substr(comma1 + 1),
        broken ? "#c0392b" : "#f39c12", broken ? 1.8 : 1.0);
  }
  svg += "</g></svg>";
  return svg;
}

}  // namespace cellbreak::compare
