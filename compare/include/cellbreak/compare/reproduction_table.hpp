// The paper's observations (docs/design.md, "The paper's results") as one row each, with
// the paper's value, ours per method (with its uncertainty where there is one: a 95 %
// bootstrap interval over configurations, or the standard deviation over runs) and an
// automatic verdict per method (agrees, differs, not estimable, not run) by the row's
// stated rule (docs/compare.md, "The reproduction table"); and report/reproduction.md,
// the Markdown table generated from these rows.
#pragma once

#include <string>
#include <vector>

namespace cellbreak::compare {

struct CampaignSummary;

struct ReproductionValue {
  std::string status = "not run";  // "value", "not estimable" or "not run"
  double value = 0;
  double low = 0, high = 0;  // the 95 % interval, when has_interval
  double spread = 0;         // the standard deviation, when has_spread
  bool has_interval = false;
  bool has_spread = false;
  std::string verdict = "not run";  // "agrees", "differs", "not estimable", "not run"
};

struct ReproductionRow {
  std::string observation;
  std::string where;  // "eta 2", "all runs"
  std::string paper;  // the paper's value, as it states it
  std::string rule;   // when ours agrees
  ReproductionValue dem, fem;
};

std::vector<ReproductionRow> reproduction_rows(const CampaignSummary& summary);

// "0.987 [0.95, 1.02]" (95 % interval), "0.54 ± 0.15" (std), or the status ("not run").
std::string reproduction_value_text(const ReproductionValue& value);

// report/reproduction.md: a header (campaign, `version` when not empty, the counts of
// runs done, failed and missing) and the table.
std::string reproduction_markdown(const CampaignSummary& summary, const std::string& version);

}  // namespace cellbreak::compare
