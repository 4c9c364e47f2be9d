// Reading back what vtk_output.hpp writes, for the report's crack patterns: the entries of a
// .pvd collection and the per-bond states of an interfaces .vtp (the `bond` and `state` cell
// arrays, docs/file-formats.md). A bond written as several pieces (the FEM's segments along
// one edge) is broken when every piece is, yielding when any piece is not intact, so that the
// fragments drawn from it are those of the solver's own criterion (a bond holds while any
// piece holds). Throws InputError naming the file and what is wrong.
#pragma once

#include <filesystem>
#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::meshes {

// The DataSet entries in file order; `file` as written (relative to the .pvd directory).
std::vector<PvdEntry> read_pvd(const std::filesystem::path& path);

// One state per bond of a sample with n_bonds bonds; a bond without a segment is intact.
std::vector<BondStateKind> read_interface_states(const std::filesystem::path& path, int n_bonds);

}  // namespace cellbreak::meshes
