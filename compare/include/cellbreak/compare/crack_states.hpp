// The three states of a run the report draws as crack patterns: the Fc state (result.json's
// bonds), the failure step and the end of the run (the interfaces files of the run's .pvd
// series, vtk_input.hpp). The failure frame is the first interfaces frame at or after the
// failure time (DEM: the `time` of the failure step's curve.csv row; FEM: the step number,
// its ParaView time); the end frame is the last one. When the run's limit load was computed
// (RUNDIR/limit/, docs/limit.md) a fourth state is its collapse mechanism: the bond points
// that move (state 1) drawn as yielding. A state that cannot be read says why.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"
#include "cellbreak/meshes/result.hpp"

namespace cellbreak::compare {

struct CrackState {
  std::string name;  // "Fc", "failure", "end"
  bool ok = false;
  std::string why;    // when !ok
  std::string where;  // the file read ("result.json" for Fc)
  double time = 0;    // the frame's ParaView time (Fc: 0, not read from the series)
  std::vector<meshes::BondStateKind> bonds;
};

// Fc, failure, end (and the limit mechanism), in that order; `root` is the campaign directory
// (LoadedRun's paths are relative to it).
std::vector<CrackState> crack_states(const LoadedRun& run, const std::filesystem::path& root,
                                     int n_bonds);

}  // namespace cellbreak::compare
