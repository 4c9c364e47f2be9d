// `cellbreak ARGS...` as main() runs it (app::run_cli on a fresh CLI11 app), in a forked
// child with a time limit: exit status, stdout and stderr. Tests and the fuzz driver only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_process.hpp"
#include "commands.hpp"

namespace cellbreak::testing {

// args without the program name: {"dem", "s.json", "-o", "out"}.
inline ProcessOutcome run_cellbreak(const std::vector<std::string>& args,
                                    const std::filesystem::path& scratch,
                                    double timeout_seconds = 10.0) {
  return run_forked(
      [&args] {
        std::vector<std::string> argv_text{"cellbreak"};
        argv_text.insert(argv_text.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : argv_text) argv.push_back(a.data());
        argv.push_back(nullptr);
        CLI::App app{"cellbreak"};
        return app::run_cli(app, static_cast<int>(argv_text.size()), argv.data());
      },
      scratch, timeout_seconds);
}

}  // namespace cellbreak::testing
