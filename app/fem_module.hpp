// Loads the FEM module (libcellbreak_fem_module.so, in the directory of the running
// executable) for `cellbreak fem`; see cellbreak/fem/fem_command_entry.hpp for why the FEM
// is a module. Throws std::runtime_error naming the module's path when it cannot be loaded.
#pragma once

#include "cellbreak/fem/fem_command_entry.hpp"

namespace cellbreak::app {

const fem::FemCommandEntry& load_fem_module();

}  // namespace cellbreak::app
