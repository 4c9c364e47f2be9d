// The range tables of the docs ("| `material.cn` | in (0, 1e+12] |"), read into
// field -> range, so that the tests hold the code to the documented ranges. Tests only.
#pragma once

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "cli_process.hpp"
#include "range_text.hpp"

namespace cellbreak::testing {

// Rows of every two-column table whose first cell is a `field` and whose second parses
// as a range; a later table of the same file may not redefine a field.
inline std::map<std::string, DocumentedRange> documented_ranges(const std::filesystem::path& md) {
  std::map<std::string, DocumentedRange> out;
  std::istringstream in(read_whole_file(md));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto close = line.find("` | ");
    if (close == std::string::npos) continue;
    const std::string field = line.substr(3, close - 3);
    const std::string rest = line.substr(close + 4);
    if (const auto range = parse_range(rest)) out.emplace(field, *range);
  }
  return out;
}

}  // namespace cellbreak::testing
