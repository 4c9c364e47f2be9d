// sample.json: the versioned file format of a Sample (format "cellbreak-sample").
//
// write_sample() produces a deterministic text (fixed key order, shortest round-trip
// decimal form of every double), so write -> read -> write is byte-identical and the
// same sample always gives the same bytes. read_sample() parses and validates
// (validate_sample): malformed JSON, unknown format or version, missing or ill-typed
// field, or a broken invariant throws InputError with a one-line message naming the
// file and the field.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

std::string sample_to_json_text(const Sample& sample);
// `source` names the file in error messages.
Sample sample_from_json_text(const std::string& text, const std::string& source);

void write_sample(const Sample& sample, const std::filesystem::path& path);
Sample read_sample(const std::filesystem::path& path);

}  // namespace cellbreak::meshes
