// Reading a documented range back from its text ("in [1, 10]", "an integer in [4, 1000000]",
// "0 or in (0, 1e+12]"), as the help of an option or a table of the docs states it, and
// deciding independently of the code under test whether a value lies in it. Tests only.
#pragma once

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

namespace cellbreak::testing {

struct DocumentedRange {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false, integer = false, or_zero = false;

  bool contains(double x) const {
    if (!std::isfinite(x)) return false;
    if (integer && x != std::floor(x)) return false;
    if (or_zero && x == 0.0) return true;
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};

// The range at the start of `text` (trailing text ignored); nullopt when it is none.
inline std::optional<DocumentedRange> parse_range(std::string text) {
  DocumentedRange r;
  const auto eat = [&](const std::string& prefix) {
    if (text.rfind(prefix, 0) != 0) return false;
    text = text.substr(prefix.size());
    return true;
  };
  r.or_zero = eat("0 or ");
  r.integer = eat("an integer in ");
  if (!r.integer && !eat("in ")) return std::nullopt;
  if (text.empty() || (text[0] != '[' && text[0] != '(')) return std::nullopt;
  r.lo_open = text[0] == '(';
  char* end = nullptr;
  r.lo = std::strtod(text.c_str() + 1, &end);
  if (*end != ',') return std::nullopt;
  r.hi = std::strtod(end + 1, &end);
  if (*end != ']' && *end != ')') return std::nullopt;
  r.hi_open = *end == ')';
  return r;
}

}  // namespace cellbreak::testing
