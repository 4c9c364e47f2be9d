#include "fem_module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace cellbreak::app {

const fem::FemCommandEntry& load_fem_module() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("fem: cannot locate the running executable: " + ec.message());
  const fs::path module = exe.parent_path() / "libcellbreak_fem_module.so";
  // RTLD_GLOBAL: Open MPI opens its own plugins, which look up the MPI library's symbols in
  // the global scope. The module is never closed: deal.II, PETSc and MPI register exit-time
  // handlers that must find their code mapped.
  void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    throw std::runtime_error(
        fmt::format("fem: cannot load the FEM module {}: {}", module.string(), dlerror()));
  }
  using EntryFunction = const fem::FemCommandEntry* (*)();
  const auto entry = reinterpret_cast<EntryFunction>(dlsym(handle, "cellbreak_fem_command_entry"));
  if (entry == nullptr) {
    throw std::runtime_error(
        fmt::format("fem: {} has no cellbreak_fem_command_entry: {}", module.string(), dlerror()));
  }
  return *entry();
}

}  // namespace cellbreak::app
