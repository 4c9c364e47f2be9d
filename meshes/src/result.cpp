#include "cellbreak/meshes/result.hpp"

#include <numbers>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/sample_fingerprint.hpp"

namespace cellbreak::meshes {

const char* to_string(BondStateKind state) {
  switch (state) {
    case BondStateKind::kIntact:
      return "intact";
    case BondStateKind::kYielding:
      return "yielding";
    case BondStateKind::kBroken:
      return "broken";
  }
  return "intact";
}

BondStateKind bond_state_from_string(const std::string& text, const std::string& source) {
  if (text == "intact") return BondStateKind::kIntact;
  if (text == "yielding") return BondStateKind::kYielding;
  if (text == "broken") return BondStateKind::kBroken;
  throw InputError(source + ": unknown bond state '" + text + "' (intact, yielding, broken)");
}

const char* to_string(FailureCriterion criterion) {
  switch (criterion) {
    case FailureCriterion::kNone:
      return "none";
    case FailureCriterion::kSplit:
      return "split";
    case FailureCriterion::kEquilibriumLost:
      return "equilibrium-lost";
  }
  return "none";
}

FailureCriterion failure_criterion_from_string(const std::string& text, const std::string& source) {
  for (auto c :
       {FailureCriterion::kNone, FailureCriterion::kSplit, FailureCriterion::kEquilibriumLost}) {
    if (text == to_string(c)) return c;
  }
  throw InputError(source + ": unknown failure criterion '" + text +
                   "' (none, split, equilibrium-lost)");
}

const char* to_string(Platen platen) {
  return platen == Platen::kTop ? "top" : "bottom";
}

Platen platen_from_string(const std::string& text, const std::string& source) {
  if (text == "bottom") return Platen::kBottom;
  if (text == "top") return Platen::kTop;
  throw InputError(source + ": unknown platen '" + text + "' (bottom, top)");
}

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kFailed:
      return "failed";
    case StopReason::kMaxSteps:
      return "max-steps";
    case StopReason::kPlatenTravel:
      return "platen-travel";
    case StopReason::kNewtonFailed:
      return "newton-failed";
    case StopReason::kNonFinite:
      return "non-finite";
    case StopReason::kIntegrationStalled:
      return "integration-stalled";
  }
  return "max-steps";
}

StopReason stop_reason_from_string(const std::string& text, const std::string& source) {
  for (auto r :
       {StopReason::kFailed, StopReason::kMaxSteps, StopReason::kPlatenTravel,
        StopReason::kNewtonFailed, StopReason::kNonFinite, StopReason::kIntegrationStalled}) {
    if (text == to_string(r)) return r;
  }
  throw InputError(source + ": unknown stop reason '" + text +
                   "' (failed, max-steps, platen-travel, newton-failed, non-finite, "
                   "integration-stalled)");
}

bool is_solver_failure(StopReason reason) {
  return reason == StopReason::kNewtonFailed || reason == StopReason::kNonFinite;
}

void fill_peak_stresses(PeakResult& peak, double diameter, double cn) {
  peak.sigma_yy = peak.force / diameter;
  peak.sigma_c = 2.0 * peak.force / (std::numbers::pi * diameter);
  peak.sigma_yy_over_cn = peak.sigma_yy / cn;
  peak.sigma_c_over_cn = peak.sigma_c / cn;
}

SampleSummary summarise_sample(const Sample& sample, const std::string& path) {
  SampleSummary s;
  s.path = path;
  s.diameter = sample.diameter;
  s.eta_target = sample.generation.eta_target;
  s.eta_measured = sample.generation.eta_measured;
  s.theta_deg = sample.generation.theta_deg;
  s.configuration = sample.generation.configuration;
  s.n_cells = static_cast<int>(sample.cells.size());
  s.n_bonds = static_cast<int>(sample.bonds.size());
  s.material = sample.material;
  s.cell_centroids.reserve(sample.cells.size());
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    const std::vector<Vec2> polygon = cell_polygon(sample, static_cast<int>(c));
    s.cell_centroids.push_back(centroid(polygon));
    s.area += signed_area(polygon);
  }
  for (const Bond& b : sample.bonds) s.total_bond_length += b.length;
  s.fingerprint = sample_fingerprint(sample);
  return s;
}

}  // namespace cellbreak::meshes
