// One rule per physical quantity: the closed or open interval a number read from a file
// or the command line must lie in, with the text that names it in every error
// ("must be in (0, 1e+12]"). The ranges of the sample's quantities live here, once, and
// are used by the generator, the sample.json reader, the `cellbreak sample` options and
// the campaign file; a value outside them is bad input (exit 2), never a silent default.
// `or_zero` marks the quantities where 0 means "choose automatically".
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace cellbreak::meshes {

// Written with designated initializers, the options by name: {.lo = 1, .hi = 64, .integer = true}.
struct QuantityRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;
  bool integer = false;  // whole numbers only (checked before any narrowing)
  bool or_zero = false;  // 0 is accepted besides [lo, hi]

  // Finite, in the interval (or 0 when or_zero), whole when integer.
  bool contains(double x) const;
  // "in [1, 10]", "in (0, 1e+12]", "0 or in [1e-09, 1]", "an integer in [4, 1000000]".
  std::string text() const;
};

// Throws InputError("<source>: <field>: must be <text()> (got <x>)").
void require_in_range(double x, const QuantityRange& range, const std::string& source,
                      const std::string& field);

// An integer given as a double (a JSON or command-line number), checked against the range
// before it is narrowed to the caller's type.
std::int64_t require_integer_in_range(double x, const QuantityRange& range,
                                      const std::string& source, const std::string& field);

namespace ranges {

inline constexpr double kIntMax = std::numeric_limits<int>::max();

// Sample generation (GeneratorParameters, sample.json's "generation").
inline constexpr QuantityRange eta{1.0, 10.0};
inline constexpr QuantityRange eta_measured{0.5, 20.0};
inline constexpr QuantityRange stretch{1.0, 100.0};
inline constexpr QuantityRange theta_deg{-360.0, 360.0};
inline constexpr QuantityRange configuration{.lo = 0.0, .hi = kIntMax, .integer = true};
inline constexpr QuantityRange n_reference{.lo = 4.0, .hi = 1e6, .integer = true};
inline constexpr QuantityRange n_cells{.lo = 1.0, .hi = 1e7, .integer = true};
inline constexpr QuantityRange lloyd_iterations{.lo = 0.0, .hi = 1e5, .integer = true};
inline constexpr QuantityRange boundary_segments{.lo = 8.0, .hi = 1e5, .integer = true};
// A sample file may hold any regular polygon (a hand-made square is the 4-gon).
inline constexpr QuantityRange polygon_sides{.lo = 3.0, .hi = 1e5, .integer = true};
inline constexpr QuantityRange seed{.lo = 0.0, .hi = 18446744073709551615.0, .integer = true};
inline constexpr QuantityRange diameter{1e-6, 100.0};  // m: from a micron to 100 m
inline constexpr QuantityRange bond_length_total{.lo = 0.0, .hi = 1e12, .lo_open = true};  // m

// Material (sample.json's and the campaign file's "material", `cellbreak sample`).
inline constexpr QuantityRange cn{1.0, 1e12};         // Pa
inline constexpr QuantityRange ct{1.0, 1e12};         // Pa
inline constexpr QuantityRange gamma{1e-6, 1e9};      // J/m^2
inline constexpr QuantityRange friction{0.0, 100.0};  // Coulomb coefficient
inline constexpr QuantityRange density{1e-3, 1e6};    // kg/m^3
inline constexpr QuantityRange young{1e3, 1e15};      // Pa
inline constexpr QuantityRange poisson{.lo = -1.0, .hi = 0.5, .lo_open = true, .hi_open = true};

// Loading (sample.json's "loading", `cellbreak sample`, `cellbreak dem` overrides).
inline constexpr QuantityRange load_increment{1e-9, 1.0};  // per step, units of Cn d
inline constexpr QuantityRange time_step{1e-12, 1e-2};     // s

}  // namespace ranges

}  // namespace cellbreak::meshes
