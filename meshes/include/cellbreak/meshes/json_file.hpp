// Reading a JSON document for any cellbreak reader: a syntax error or a number beyond
// the double range (1e999) becomes one InputError line naming the file and, where known,
// the line and column ("camp.json: malformed JSON: number '1e999' at line 3, column 10
// is beyond the range of a finite double"); a file that cannot be opened names the file.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace cellbreak::meshes {

// `source` names the document in errors.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);
nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace cellbreak::meshes
