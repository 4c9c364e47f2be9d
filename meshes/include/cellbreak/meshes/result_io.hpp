// result.json (format "cellbreak-result"): deterministic writer (fixed key order,
// round-trip decimals: the same run gives the same bytes) and validating reader that
// throws InputError naming the file and field.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/meshes/result.hpp"

namespace cellbreak::meshes {

std::string result_to_json_text(const Result& result);
Result result_from_json_text(const std::string& text, const std::string& source);
void write_result(const Result& result, const std::filesystem::path& path);
Result read_result(const std::filesystem::path& path);

}  // namespace cellbreak::meshes
