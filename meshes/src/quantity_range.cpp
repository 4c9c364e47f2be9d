#include "cellbreak/meshes/quantity_range.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::meshes {

bool QuantityRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (integer && x != std::floor(x)) return false;
  if (or_zero && x == 0.0) return true;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

namespace {

// Whole numbers as such (2147483647), others in the shortest form that reads back.
std::string bound_text(double x) {
  if (x == std::floor(x) && std::abs(x) < 1e10) return fmt::format("{:.0f}", x);
  const std::string brief = fmt::format("{:g}", x);
  return std::stod(brief) == x ? brief : fmt::format("{}", x);
}

}  // namespace

std::string QuantityRange::text() const {
  const std::string interval = fmt::format("{}{}, {}{}", lo_open ? "(" : "[", bound_text(lo),
                                           bound_text(hi), hi_open ? ")" : "]");
  return fmt::format("{}{}{}", or_zero ? "0 or " : "", integer ? "an integer in " : "in ",
                     interval);
}

void require_in_range(double x, const QuantityRange& range, const std::string& source,
                      const std::string& field) {
  if (!range.contains(x)) {
    throw InputError(fmt::format("{}: {}: must be {} (got {})", source, field, range.text(), x));
  }
}

std::int64_t require_integer_in_range(double x, const QuantityRange& range,
                                      const std::string& source, const std::string& field) {
  require_in_range(x, range, source, field);
  // The ranges of integers stay below 2^63 except the seed's, read as unsigned elsewhere.
  return static_cast<std::int64_t>(x);
}

}  // namespace cellbreak::meshes
