// summary.json: the CampaignSummary serialised once, deterministically (sorted keys, null
// for a missing number since JSON has no NaN). Every number of the report is in it.
#pragma once

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

nlohmann::json summary_to_json(const CampaignSummary& summary);

nlohmann::json to_json(const Verdict& verdict);
nlohmann::json to_json(const Stats& stats);
// null when not finite.
nlohmann::json number_or_null(double value);

}  // namespace cellbreak::compare
