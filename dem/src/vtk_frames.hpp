// The DEM's ParaView frames: cells_NNNN.vtp (polygons in current position with id,
// fragment_id, velocity), bonds_NNNN.vtp (lines centroid to centroid with f_n, f_t,
// state) and interfaces_NNNN.vtp (the shared format of meshes' write_interfaces_vtp).
#pragma once

#include <filesystem>

#include "cellbreak/dem/bodies.hpp"
#include "cellbreak/meshes/sample.hpp"
#include "frame.hpp"

namespace cellbreak::dem {

void write_cells_vtp(const Frame& frame, const Bodies& bodies, const std::filesystem::path& path);
void write_bonds_vtp(const Frame& frame, const meshes::Sample& sample,
                     const std::filesystem::path& path);
void write_interfaces(const Frame& frame, const meshes::Sample& sample,
                      const std::filesystem::path& path);

}  // namespace cellbreak::dem
