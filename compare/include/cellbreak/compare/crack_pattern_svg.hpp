// Crack-pattern thumbnail of one run at the onset of failure: the sample's cells
// (reference geometry) as SVG polygons with the bonds broken at failure drawn along their
// shared edges (yielding ones in a lighter colour). The states are result.json's bonds,
// which describe the failure state (never the end of the run). The same picture for DEM
// and FEM, so the two methods' patterns sit side by side in the report.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::compare {

// bond_states in the sample's bond order (extra or missing entries are ignored).
std::string crack_pattern_svg(const meshes::Sample& sample,
                              const std::vector<meshes::BondStateKind>& bond_states,
                              int size_px = 180);

}  // namespace cellbreak::compare
