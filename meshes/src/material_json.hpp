// The material block, written and read the same way by sample.json and result.json.
#pragma once

#include "cellbreak/meshes/sample.hpp"
#include "json_format.hpp"

namespace cellbreak::meshes {

json_format::Ordered material_json(const Material& material);
// Reads the fields; range checks are validate_material's.
Material read_material(const json_format::Object& block);

}  // namespace cellbreak::meshes
