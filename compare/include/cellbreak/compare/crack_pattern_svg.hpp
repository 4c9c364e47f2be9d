// Crack-pattern thumbnail of one run: the sample's cells (reference geometry) as SVG
// polygons with the bonds broken at the end of the run drawn along their shared edges
// (yielding ones in a lighter colour). The same picture for DEM and FEM, so the two
// methods' patterns sit side by side in the report.
#pragma once

#include <string>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::compare {

std::string crack_pattern_svg(const meshes::Sample& sample, const meshes::Result& result,
                              int size_px = 180);

}  // namespace cellbreak::compare
