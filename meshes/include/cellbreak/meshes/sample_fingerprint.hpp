// A fingerprint of a sample: 64-bit FNV-1a over the exact bit patterns of its geometry
// (diameter, vertices, cells, bonds) and material, as 16 hex digits. Two results carry the
// same fingerprint only if they were computed on the identical sample, which is what
// compare and the run-directory check need; loading settings are not part of it.
#pragma once

#include <string>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

std::string sample_fingerprint(const Sample& sample);

}  // namespace cellbreak::meshes
