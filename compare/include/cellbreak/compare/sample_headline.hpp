// The headline per sample (docs/compare.md, "The headline per sample"): with rigid grains, each
// sample's FEM/DEM strength ratio against the headline's tolerance at its (eta, theta), and for
// each sample the methods' Fc over the limit loads of their own platen contacts, so that a
// failing sample names the method farther from its limit load. The per-(eta, theta) headline
// compares means over configurations; this counts the samples behind them.
#pragma once

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// Every sample where both the DEM and the rigid FEM ran, in the campaign's run order; empty
// without fem_rigid. Needs summary.runs, spec and path_spread.
SampleHeadline sample_headline(const CampaignSummary& summary);

}  // namespace cellbreak::compare
