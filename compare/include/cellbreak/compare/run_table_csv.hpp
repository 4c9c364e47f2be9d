// The per-run records of a summary as one CSV table, for a results page that must stay small.
// summary.json lists every run with its analysis and limit loads as nested objects whose keys
// repeat in every entry; at the paper campaign's 1 383 jobs that alone is over 2 MiB. The page
// keeps summary.json with each run's identification and status only, and moves the run's
// detail (`analysis`, `limit`, `first_loss_sigma_c_over_cn`) into `runs.csv`: one row per run
// in summary order, one column per field path (`analysis.model.anisotropy_term`), each cell the
// value's JSON text (numbers round-trip exactly, strings bare unless quoting is needed, null
// empty). Nothing is computed here: both files are rewritings of the one summary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cellbreak::compare {

// The name a results page gives the table; a page summary names it in `runs_table`.
inline constexpr const char* kRunsTableFile = "runs.csv";

// The summary of a results page: `summary` with the per-run detail removed from `runs[]`
// and `runs_table` set to kRunsTableFile.
nlohmann::json page_summary(const nlohmann::json& summary);

// runs.csv of `summary["runs"]`: a header of dotted field paths (in the order they first
// appear, each object's keys in its own order) and one row per run.
std::string runs_csv(const nlohmann::json& summary);

// One CSV line (RFC 4180 quoting, no line breaks inside fields) split into its fields; a
// malformed line (an unterminated quote, text after a closing quote) throws InputError
// naming `where`.
std::vector<std::string> parse_csv_line(const std::string& line, const std::string& where);

// The problems of a page summary's runs.csv at `table` against `summary`: a missing or
// unreadable file, a header without `job`, a row count or a job order other than runs[], a
// row of the wrong width, a numeric cell that is not finite. Empty when it is sound.
std::vector<std::string> check_runs_table(const nlohmann::json& summary,
                                          const std::filesystem::path& table);

}  // namespace cellbreak::compare
