#include "cellbreak/compare/crack_states.hpp"

#include <algorithm>
#include <cmath>

#include "cellbreak/compare/force_curves.hpp"
#include "cellbreak/meshes/vtk_input.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;

namespace {

// The failure time in the series' time unit, NaN when the run has none.
double failure_time(const LoadedRun& run, const fs::path& root) {
  if (run.failure_step < 0) return kMissing;
  if (run.job.method != "dem") return run.failure_step;  // FEM: ParaView time = step
  auto columns = read_csv_columns(root / run.curve_csv, {"step", "time"});
  for (std::size_t k = 0; k < columns["step"].size(); ++k) {
    if (columns["step"][k] == run.failure_step) return columns["time"][k];
  }
  return kMissing;
}

bool is_interfaces(const meshes::PvdEntry& e) {
  return fs::path(e.file).filename().string().rfind("interfaces", 0) == 0;
}

}  // namespace

std::vector<CrackState> crack_states(const LoadedRun& run, const fs::path& root, int n_bonds) {
  CrackState fc{"Fc", true, "", "result.json", 0, run.bond_states};
  CrackState failure{"failure", false, "no .pvd series", "", 0, {}};
  CrackState end{"end", false, "no .pvd series", "", 0, {}};
  if (run.pvd.empty()) return {fc, failure, end};
  try {
    const fs::path pvd = root / run.pvd;
    std::vector<meshes::PvdEntry> frames = meshes::read_pvd(pvd);
    std::erase_if(frames, [](const auto& e) { return !is_interfaces(e); });
    std::stable_sort(frames.begin(), frames.end(),
                     [](const auto& a, const auto& b) { return a.time < b.time; });
    if (frames.empty()) {
      failure.why = end.why = "no interfaces frame in " + run.pvd;
      return {fc, failure, end};
    }
    const auto read = [&](CrackState& s, const meshes::PvdEntry& e) {
      s.where = (fs::path(run.pvd).parent_path() / e.file).string();
      s.time = e.time;
      s.bonds = meshes::read_interface_states(pvd.parent_path() / e.file, n_bonds);
      s.ok = true;
    };
    read(end, frames.back());
    const double t = failure_time(run, root);
    if (!std::isfinite(t)) {
      failure.why = "no failure";
    } else {
      const double eps = 1e-9 * std::max(1.0, std::abs(t));
      const auto it = std::find_if(frames.begin(), frames.end(),
                                   [&](const auto& e) { return e.time >= t - eps; });
      read(failure, it == frames.end() ? frames.back() : *it);
    }
  } catch (const std::exception& e) {
    if (!failure.ok) failure.why = e.what();
    if (!end.ok) end.why = e.what();
  }
  std::vector<CrackState> states{fc, failure, end};
  // The run's limit mechanism (docs/limit.md), when its limit load was computed.
  const fs::path limit_dir = fs::path(run.pvd).parent_path().parent_path() / "limit";
  const fs::path limit_vtp = root / limit_dir / "vtk" / "interfaces_0000.vtp";
  if (fs::is_regular_file(limit_vtp)) {
    CrackState limit{
        "limit mechanism", false, "", (limit_dir / "vtk/interfaces_0000.vtp").string(), 0, {}};
    try {
      limit.bonds = meshes::read_interface_states(limit_vtp, n_bonds);
      limit.ok = true;
    } catch (const std::exception& e) {
      limit.why = e.what();
    }
    states.push_back(limit);
  }
  return states;
}

}  // namespace cellbreak::compare
