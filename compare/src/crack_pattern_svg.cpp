#include "cellbreak/compare/crack_pattern_svg.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "cellbreak/meshes/fragments.hpp"

namespace cellbreak::compare {

const std::vector<std::string>& fragment_palette() {
  static const std::vector<std::string> palette{"#8fb8de", "#f2c14e", "#9ccf8f", "#e59a9a",
                                                "#b9a3d9", "#7fd1c7", "#e8b07d", "#c9c96f"};
  return palette;
}

std::string crack_pattern_svg(const meshes::Sample& sample,
                              const std::vector<meshes::BondStateKind>& bond_states, int size_px,
                              const std::string& caption) {
  const double r = 0.5 * sample.diameter;
  const double scale = 0.5 * size_px / (1.04 * r);
  const int height = caption.empty() ? size_px : size_px + 14;
  const auto xy = [&](meshes::Vec2 p) {
    return std::pair{0.5 * size_px + scale * p.x, 0.5 * size_px - scale * p.y};
  };
  std::vector<meshes::BondStateKind> states(sample.bonds.size(), meshes::BondStateKind::kIntact);
  std::copy_n(bond_states.begin(), std::min(bond_states.size(), states.size()), states.begin());
  std::vector<char> cohesive(states.size());
  for (std::size_t b = 0; b < states.size(); ++b) cohesive[b] = meshes::is_cohesive(states[b]);
  meshes::FragmentFinder finder(sample);
  finder.update(cohesive);
  std::map<int, std::string> colour_of;  // fragment id -> fill
  std::size_t rank = 0;
  for (const meshes::Fragment& f : finder.fragments()) {  // largest first
    const bool debris = f.area < kDebrisFraction * finder.total_area();
    colour_of[f.id] =
        debris ? kDebrisColour : fragment_palette()[rank++ % fragment_palette().size()];
  }
  std::map<std::string, std::vector<int>> cells_of;  // fill -> cells, one group each
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    cells_of[colour_of.at(finder.fragment_of_cell()[c])].push_back(static_cast<int>(c));
  }

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"crack\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">",
      size_px, height);
  for (const auto& [fill, cells] : cells_of) {
    svg += fmt::format("<g fill=\"{}\" stroke=\"#9a9a9a\" stroke-width=\"0.4\">", fill);
    for (int c : cells) {
      svg += "<polygon points=\"";
      for (int v : sample.cells[static_cast<std::size_t>(c)]) {
        const auto [x, y] = xy(sample.vertices[v]);
        svg += fmt::format("{:.1f},{:.1f} ", x, y);
      }
      svg.back() = '"';
      svg += "/>";
    }
    svg += "</g>";
  }
  // One path per bond state (a move-line pair per bond): a fifth of the size of one <line>
  // element per bond.
  std::string broken_path, yielding_path;
  for (std::size_t b = 0; b < states.size(); ++b) {
    if (states[b] == meshes::BondStateKind::kIntact) continue;
    const auto& bond = sample.bonds[b];
    const auto [x0, y0] = xy(sample.vertices[bond.v0]);
    const auto [x1, y1] = xy(sample.vertices[bond.v1]);
    std::string& path = states[b] == meshes::BondStateKind::kBroken ? broken_path : yielding_path;
    path += fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", x0, y0, x1, y1);
  }
  if (!yielding_path.empty()) {
    svg +=
        "<path fill=\"none\" stroke=\"#f39c12\" stroke-width=\"1\" stroke-linecap=\"round\" "
        "d=\"" +
        yielding_path + "\"/>";
  }
  if (!broken_path.empty()) {
    svg +=
        "<path fill=\"none\" stroke=\"#c0392b\" stroke-width=\"1.8\" stroke-linecap=\"round\" "
        "d=\"" +
        broken_path + "\"/>";
  }
  if (!caption.empty()) {
    svg += fmt::format(
        "<text x=\"{}\" y=\"{}\" font-size=\"11\" font-family=\"sans-serif\" "
        "text-anchor=\"middle\">{}</text>",
        0.5 * size_px, size_px + 11, caption);
  }
  svg += "</svg>";
  return svg;
}

std::vector<std::string> fragment_colours_of_svg(const std::string& svg) {
  std::vector<std::string> colours;
  const std::string key = "<g fill=\"";
  for (auto at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const auto start = at + key.size();
    const std::string fill = svg.substr(start, svg.find('"', start) - start);
    if (std::find(colours.begin(), colours.end(), fill) == colours.end()) colours.push_back(fill);
  }
  return colours;
}

}  // namespace cellbreak::compare
