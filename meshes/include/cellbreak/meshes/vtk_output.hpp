// ParaView output shared by both methods: the sample as polygons with cell data, the
// interfaces file (line segments along cell edges with state, w/Gc, f_n, f_t: one
// ParaView threshold on `state` shows the crack pattern of either method,
// docs/file-formats.md), and the .pvd collection that ties a time series together. Every file
// goes through a temporary name and a rename.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/meshes/sample.hpp"

class vtkPolyData;

namespace cellbreak::meshes {

// Any polydata as a binary .vtp, through a temporary name and a rename (for the
// method-specific files: DEM cells and bonds).
void write_polydata_vtp(vtkPolyData* data, const std::filesystem::path& path);

// The sample: polygons with cell data id, area, aspect_ratio, long_axis_angle (degrees),
// and the bonds as lines between the two edge vertices with length and normal_angle.
void write_sample_vtp(const Sample& sample, const std::filesystem::path& path);

// One interface segment per bond (or per piece of a bond), in current coordinates.
struct InterfaceSegment {
  Vec2 p0;
  Vec2 p1;
  int bond = 0;   // index in the sample's bond list
  int state = 0;  // 0 intact, 1 yielding, 2 broken (BondStateKind order)
  double w_over_gc = 0;
  double f_n = 0;  // N per unit length of edge, compression > 0
  double f_t = 0;
};
void write_interfaces_vtp(const std::vector<InterfaceSegment>& segments,
                          const std::filesystem::path& path);

// A .pvd collection: one entry per (time, file); files relative to the .pvd directory.
struct PvdEntry {
  double time = 0;
  std::string file;
  int part = 0;  // several files at the same time step (cells, bonds, interfaces)
};
void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& path);

}  // namespace cellbreak::meshes
