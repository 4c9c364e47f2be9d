// Running a campaign: every job as a child process of the cellbreak executable
// (`<exe> sample ...`, `<exe> dem sample.json -o DIR ...`, `<exe> fem ...`), on N threads,
// shared between MPI ranks (OMPI_COMM_WORLD_RANK/SIZE or PMI_RANK/SIZE from the
// environment; job k goes to rank k mod R). Resumable: a job writes into DIR.partial,
// which is renamed to DIR when the child ends, and DIR/done.json (status, error) is
// written atomically last; a job with done.json is never redone, anything else is
// cleared and redone. A failed job is recorded with its exit code and last stderr line
// and the campaign goes on. Rank 0 then waits for every job of every rank.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/compare/campaign_layout.hpp"

namespace cellbreak::compare {

struct RunnerOptions {
  std::filesystem::path output;      // campaign directory
  std::filesystem::path executable;  // the cellbreak executable (default /proc/self/exe)
  int threads = 1;
  int rank = 0;
  int ranks = 1;
  bool retry_failed = false;
  double wait_poll_seconds = 0.5;
  // Run only these jobs (job_label names, `--job`); empty: every job. A name that is not a
  // job of the campaign is bad input.
  std::vector<std::string> only;
};

struct RunnerSummary {
  int jobs = 0;       // in the whole campaign (those of `only`, when given)
  int mine = 0;       // given to this rank
  int skipped = 0;    // found finished on disk
  int succeeded = 0;  // run now and ok
  int failed = 0;     // run now and failed
};

// The jobs named in `only` (job_label), in campaign order; every job when `only` is empty.
// Throws InputError naming the first name that is not a job of the campaign.
std::vector<Job> select_jobs(const CampaignSpec& spec, const std::vector<std::string>& only);

// Reads rank and size from the MPI launcher's environment variables (0, 1 without).
void rank_from_environment(int& rank, int& ranks);

// Writes DIR/campaign.json (the spec) and runs this rank's jobs (of `only`, when given);
// rank 0 then waits for all of them. Throws InputError when DIR holds a different campaign
// or `only` names a job it does not have.
RunnerSummary run_campaign(const CampaignSpec& spec, const RunnerOptions& options);

// True when the job's done.json exists; `ok` tells its status.
bool job_finished(const std::filesystem::path& job_dir, bool* ok = nullptr);

}  // namespace cellbreak::compare
