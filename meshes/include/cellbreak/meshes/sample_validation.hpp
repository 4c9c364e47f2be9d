// The invariants of a Sample (docs/file-formats.md): positive finite diameter and material
// parameters, every cell strictly convex and counter-clockwise with positive area, the
// cells tile the boundary polygon (areas sum to it, every interior edge shared by exactly
// two cells), and the bond list equals the set of interior edges. validate_sample()
// throws InputError naming `source` and the offending field on the first violation.
#pragma once

#include <string>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

// The one check of each block, used by every reader and command (ranges in
// quantity_range.hpp); fields are named "material.cn", "loading.time_step".
void validate_material(const Material& material, const std::string& source);
void validate_loading(const Loading& loading, const std::string& source);
void validate_sample(const Sample& sample, const std::string& source);

}  // namespace cellbreak::meshes
