// A whole file as a string (bytes as they are; empty when it cannot be read), for tests that
// compare output files byte for byte or look for a piece of them. Tests only.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cellbreak::testing {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace cellbreak::testing
