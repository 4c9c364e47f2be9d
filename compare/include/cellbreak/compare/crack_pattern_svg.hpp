// Crack-pattern thumbnail of one run in one state (the Fc state, the failure step or the end
// of the run): the sample's cells (reference geometry) as SVG polygons coloured by fragment
// (the clusters of cells still held by a bond that is not broken, fragments.hpp; fragments
// of less than kDebrisFraction of the disk area share one grey), with the broken bonds drawn
// along their shared edges (yielding ones in a lighter colour). Polygons are grouped by
// fragment, one <g fill> each, and the bonds of a state are one <path>, so the picture stays
// small. The same picture for DEM and FEM,
// so the two methods' patterns sit side by side in the report.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::compare {

inline constexpr double kDebrisFraction = 0.01;

// The fill colours used, in order: the fragments at least kDebrisFraction of the area,
// largest first (the palette repeats past its end), then the debris grey.
const std::vector<std::string>& fragment_palette();
inline constexpr const char* kDebrisColour = "#d0d0d0";

// bond_states in the sample's bond order (extra entries are ignored, missing ones intact).
// `caption`, when not empty, is written under the disk.
std::string crack_pattern_svg(const meshes::Sample& sample,
                              const std::vector<meshes::BondStateKind>& bond_states,
                              int size_px = 180, const std::string& caption = "");

// The distinct fill colours of the cell groups of an SVG written by crack_pattern_svg.
std::vector<std::string> fragment_colours_of_svg(const std::string& svg);

}  // namespace cellbreak::compare
