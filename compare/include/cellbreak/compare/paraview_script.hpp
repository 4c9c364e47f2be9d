// `cellbreak view`'s script: a ParaView Python script (paraview.simple) that opens the series
// of one run or of a pair (DIR/dem, DIR/fem, and each run's limit/ mechanism when present) in
// views side by side, shows the cells coloured by `fragment_id` and a Threshold on the
// interfaces' `state` (2: broken) over them, rescales each series' time to t / t_c
// (TemporalShiftScale: the DEM's time is in s, the FEM's in load steps) so that one scene
// time is the same instant of both runs, links the cameras and jumps to t / t_c = 1, the
// failure frame. Run by `pvpython view.py [SCREENSHOT.png]` or ParaView's Run Script; with a
// screenshot path (pvbatch) it saves the layout instead of waiting for the user.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cellbreak::compare {

struct ViewSeries {
  std::string name;           // "dem", "fem", "dem limit"
  std::filesystem::path pvd;  // absolute
  double tc = 1;              // the series' failure time (its last time without a failure)
  bool failed = false;        // tc is the failure time
};

// The series of DIR: a run directory (result.json) or a pair (dem/, fem/ with result.json).
// Throws InputError naming DIR when it holds neither, or a result's .pvd is missing.
std::vector<ViewSeries> view_series(const std::filesystem::path& dir);

std::string paraview_script(const std::vector<ViewSeries>& series);

}  // namespace cellbreak::compare
