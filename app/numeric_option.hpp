// Numeric command-line options with their range: every number a subcommand takes is
// declared through add_quantity(), which appends the range to the option's help text
// ("...; must be in [1, 1e+12]") and installs a check that runs on the text before CLI11
// converts it, so NaN, infinities, values out of range and integers beyond the target
// type are rejected as "--cn: must be in [1, 1e+12] (got inf)" (exit 2) and never narrowed.
// The table-driven test (tests/app) walks every option and reads its range back from
// this help text, so the documented range is the enforced one.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cellbreak/meshes/quantity_range.hpp"

namespace cellbreak::app {

// The text after which the help line states the range.
inline constexpr const char* kRangeMarker = "; must be ";

CLI::Validator range_validator(const meshes::QuantityRange& range);

template <class T>
CLI::Option* add_quantity(CLI::App* cmd, const std::string& name, T& value,
                          const std::string& description, const meshes::QuantityRange& range) {
  return cmd->add_option(name, value, description + kRangeMarker + range.text())
      ->check(range_validator(range));
}

}  // namespace cellbreak::app
