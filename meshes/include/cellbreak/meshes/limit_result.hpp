// The limit-load file (result.json with format "cellbreak-limit", method "limit",
// docs/file-formats.md): the rigid-plastic limit load of a sample for one platen contact set,
// written by limit/ and read by compare/. Like result.json it names its sample by fingerprint;
// it has no curve and no energies, only the load, the LP's status, the contact set, the
// solver's figures and the mechanism's summary. Deterministic writer (timings apart), validating
// reader (InputError naming the file and field).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/result.hpp"

namespace cellbreak::meshes {

struct LimitResult {
  std::string law;
  std::string status;  // "optimal", "unbounded" or "infeasible"
  // The sample, as result.json names it.
  std::string sample_path;
  std::string fingerprint;
  double diameter = 0.0;
  double cn = 0.0;
  int n_cells = 0;
  int n_bonds = 0;
  // Where the contact set came from: "initial" (within contact_gap of the lowest and highest
  // vertices) or "result" (contact_result: the run's result.json, as given).
  std::string contact_source = "initial";
  double contact_gap = 0.0;
  std::string contact_result;
  std::vector<PlatenContact> contacts;  // force: the LP's (statically admissible) force
  // The limit load (0 unless optimal) and its stresses.
  double force = 0.0;
  double sigma_yy_over_cn = 0.0;
  double sigma_c_over_cn = 0.0;
  // The LP.
  std::string solver;
  int rows = 0;
  int columns = 0;
  int nonzeros = 0;
  int iterations = 0;
  double platen_friction = 0.0;
  // The bond points may also carry the broken state's Coulomb friction (an upper bound on any
  // rupture history); false: the intact law's caps (absent from older files: false).
  bool broken_friction = false;
  // The collapse mechanism: points at a cap that move, split by their larger rate.
  int opening_points = 0;
  int sliding_points = 0;
  double dissipation = 0.0;  // of the mechanism at unit platen speed, W (equals force)
  nlohmann::json timings = nlohmann::json::object();  // wall time of the LP, apart
  std::string pvd;                                    // relative to the file's directory
};

inline constexpr const char* kLimitFormat = "cellbreak-limit";
inline constexpr int kLimitVersion = 1;

std::string limit_result_to_json_text(const LimitResult& result);
LimitResult limit_result_from_json_text(const std::string& text, const std::string& source);
void write_limit_result(const LimitResult& result, const std::filesystem::path& path);
LimitResult read_limit_result(const std::filesystem::path& path);

}  // namespace cellbreak::meshes
