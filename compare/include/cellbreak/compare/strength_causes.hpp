// What a run can test of a strength's causes (docs/compare.md, "Strength causes"): per eta and
// method, over the refereed runs (the DEM's; the FEM's with rigid grains when the campaign has
// them) with a strength and an initial-contact limit load, how much of the strength's scatter
// over the samples the sample's initial platen contacts account for: the square of the
// correlation of sigma_c with that limit load, and the Weibull modulus of sigma_c over its limit
// load beside sigma_c's own and the limit loads'. For the DEM also its strength at the first loss
// of equilibrium (the run without the hold, result.json solver_statistics.first_loss) beside the
// held one.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// Per eta of the spec, then per method of the spec that has runs there (StrengthCauses is in
// campaign_summary.hpp, beside the other parts of the summary).
std::vector<StrengthCauses> strength_causes(const CampaignSpec& spec,
                                            const std::vector<LoadedRun>& runs);

// r^2 of the least-squares line through (x, y); NaN for fewer than 3 pairs or no spread in
// either.
double correlation_squared(const std::vector<double>& x, const std::vector<double>& y);

// The least-squares Weibull modulus; NaN for fewer than 3 values or values all equal (within
// 1e-12 relative: round-off).
double weibull_modulus_or_missing(const std::vector<double>& strengths);

}  // namespace cellbreak::compare
