#include "numeric_option.hpp"

#include <cerrno>
#include <cstdlib>

#include <fmt/format.h>

namespace cellbreak::app {

CLI::Validator range_validator(const meshes::QuantityRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) {
          return fmt::format("'{}' is not a number; must be {}", text, range.text());
        }
        // ERANGE: beyond the double range (1e999 -> inf, 1e-999 -> 0), never a silent 0.
        if (errno == ERANGE || !range.contains(x)) {
          return fmt::format("must be {} (got {})", range.text(), text);
        }
        return std::string();
      },
      "", "range");
}

}  // namespace cellbreak::app
