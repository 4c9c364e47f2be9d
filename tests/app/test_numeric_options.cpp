// The table-driven test of every numeric option of every subcommand (`sample`, `dem`,
// `fem`, `compare`, `campaign`, `validate`; `report` has none), taken from the CLI definitions
// themselves (a new option is covered without a change here; a subcommand without a case here
// fails): each must state its range in its help text, and each of NaN, +-inf, 0, -1, 1e300, 1e-300
// and 2^32+1 is fed to it. A value outside the stated range must give exit 2, one line on stderr
// naming the option and no output, within 10 s; a value inside it must pass every check (the
// command's --dry-run: options, inputs, derived quantities, output directory) with exit 0.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../compare/synthetic_result.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cli_in_fork.hpp"
#include "commands.hpp"
#include "numeric_option.hpp"
#include "range_text.hpp"

namespace cellbreak::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kValues = {"nan", "inf",   "-inf",   "0",
                                          "-1",  "1e300", "1e-300", "4294967297"};

struct NumericOption {
  std::string name;  // --cells
  DocumentedRange range;
};

// Every option of the subcommand that takes a number, with the range its help states.
std::vector<NumericOption> numeric_options(const std::string& command) {
  CLI::App app;
  int status = 0;
  app::add_all_commands(app, status);
  const CLI::App* sub = app.get_subcommand(command);
  std::vector<NumericOption> out;
  const std::set<std::string> numeric_types = {"FLOAT", "INT", "UINT", "NUMBER"};
  for (const CLI::Option* opt : sub->get_options()) {
    if (opt->get_expected_min() == 0) continue;  // a flag
    if (!numeric_types.contains(opt->get_type_name())) continue;
    const std::string description = opt->get_description();
    const auto at = description.find(app::kRangeMarker);
    const std::string name = opt->get_name();
    if (at == std::string::npos) {
      ADD_FAILURE() << command << " " << name << ": numeric option without a stated range";
      continue;
    }
    const auto range = parse_range(description.substr(at + std::string(app::kRangeMarker).size()));
    if (!range) {
      ADD_FAILURE() << command << " " << name << ": unreadable range in '" << description << "'";
      continue;
    }
    out.push_back({name, *range});
  }
  return out;
}

class NumericOptions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cellbreak_numeric_options_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meshes::GeneratorParameters p;
    p.n_reference = 20;
    p.lloyd_iterations = 5;
    const meshes::Sample sample = meshes::generate_sample(p);
    meshes::write_sample(sample, dir_ / "s.json");
    // Two results of that sample, for `compare` (its --dry-run reads and checks them).
    compare::testing::write_synthetic_run(sample, dir_ / "s.json", "dem", 1.0, dir_ / "dem");
    compare::testing::write_synthetic_run(sample, dir_ / "s.json", "fem", 0.8, dir_ / "fem");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Feeds every value to every numeric option of `command`.
  void check_command(const std::string& command) {
    const std::vector<NumericOption> options = numeric_options(command);
    ASSERT_FALSE(options.empty());
    int cases = 0, rejected = 0;
    for (const NumericOption& option : options) {
      for (const std::string& value : kValues) {
        const fs::path case_dir = dir_ / ("case_" + std::to_string(cases++));
        const fs::path out = case_dir / "out";
        std::vector<std::string> argv = arguments(command, out);
        for (const std::string& a : needed_with(command, option.name)) argv.push_back(a);
        argv.push_back(option.name + "=" + value);
        const bool inside = option.range.contains(std::strtod(value.c_str(), nullptr));
        if (inside) argv.push_back("--dry-run");
        const ProcessOutcome o = run_cellbreak(argv, case_dir / "io", 10.0);
        const std::string what = command + " " + option.name + "=" + value;
        ASSERT_FALSE(o.timed_out) << what << ": still running after 10 s";
        if (inside) {
          EXPECT_EQ(o.exit_code, 0) << what << " lies in the stated range but: " << o.err;
        } else {
          ++rejected;
          EXPECT_EQ(o.exit_code, 2) << what << ": " << o.err;
          EXPECT_TRUE(one_line(o.err)) << what << ": stderr '" << o.err << "'";
          EXPECT_NE(o.err.find(option.name), std::string::npos) << what << ": " << o.err;
          EXPECT_FALSE(fs::exists(out)) << what << ": wrote " << out;
        }
      }
    }
    std::printf("cellbreak %s: %zu numeric options, %d cases, %d rejected, %d accepted\n",
                command.c_str(), options.size(), cases, rejected, cases - rejected);
  }

  // The command's required arguments, its output under `out`.
  std::vector<std::string> arguments(const std::string& command, const fs::path& out) const {
    if (command == "sample") return {command, "-o", (out / "s.json").string()};
    if (command == "dem" || command == "fem" || command == "limit")
      return {command, (dir_ / "s.json").string(), "-o", out.string()};
    if (command == "compare")
      return {command,
              (dir_ / "dem").string(),
              (dir_ / "fem").string(),
              "-o",
              (out / "c.json").string(),
              "--csv-dir",
              (out / "csv").string()};
    if (command == "campaign") return {command, "--preset", "quick", "-o", out.string()};
    if (command == "validate") return {command, "-o", out.string()};
    ADD_FAILURE() << "no arguments known for subcommand " << command;
    return {command};
  }

  // Options that act only together with another, which refuses them alone (exit 2).
  static std::vector<std::string> needed_with(const std::string& command,
                                              const std::string& option) {
    if (command == "dem" && option.rfind("--anderson-", 0) == 0) {
      return {"--acceleration", "anderson"};
    }
    return {};
  }

  fs::path dir_;
};

// Every subcommand has its case below: a new one fails here until it has.
TEST(NumericOptionsCoverage, EverySubcommandIsTested) {
  CLI::App app;
  int status = 0;
  app::add_all_commands(app, status);
  std::set<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.insert(sub->get_name());
  const std::set<std::string> tested = {"sample",   "dem",      "fem",    "limit", "compare",
                                        "campaign", "validate", "report", "view"};
  for (const std::string& name : names) EXPECT_TRUE(tested.contains(name)) << name;
}

TEST_F(NumericOptions, Sample) {
  check_command("sample");
}
TEST_F(NumericOptions, Dem) {
  check_command("dem");
}
#ifdef CELLBREAK_HAVE_FEM_COMMAND
TEST_F(NumericOptions, Fem) {
  check_command("fem");
}
#endif
TEST_F(NumericOptions, Limit) {
  check_command("limit");
}
TEST_F(NumericOptions, Compare) {
  check_command("compare");
}
TEST_F(NumericOptions, Campaign) {
  check_command("campaign");
  // In range: the dry run reads the preset, counts its jobs and writes nothing.
  const fs::path out = dir_ / "dry" / "out";
  const ProcessOutcome o =
      run_cellbreak({"campaign", "--preset", "quick", "-o", out.string(), "-j", "2", "--dry-run"},
                    dir_ / "dry" / "io", 10.0);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find(" jobs, not run"), std::string::npos) << o.out;
  EXPECT_FALSE(fs::exists(out));
}
TEST_F(NumericOptions, Validate) {
  check_command("validate");
}
// `report` has no numeric option (its one argument is a directory); its bad input, a
// directory that is not a campaign's, is one line and exit 2, nothing written.
TEST_F(NumericOptions, Report) {
  EXPECT_TRUE(numeric_options("report").empty());
  const fs::path bad = dir_ / "not_a_campaign";
  fs::create_directories(bad);
  for (const fs::path& dir : {bad, dir_ / "missing"}) {
    for (const char* dry : {"", "--dry-run"}) {
      std::vector<std::string> argv{"report", dir.string()};
      if (*dry != 0) argv.push_back(dry);
      const ProcessOutcome o = run_cellbreak(argv, dir_ / "io", 10.0);
      EXPECT_EQ(o.exit_code, 2) << dir << " " << dry << ": " << o.err;
      EXPECT_TRUE(one_line(o.err)) << o.err;
      EXPECT_NE(o.err.find("CAMPAIGN_DIR: " + dir.string()), std::string::npos) << o.err;
      EXPECT_FALSE(fs::exists(dir / "report"));
    }
  }
}

// `view` has no numeric option either; a directory without results (and one that does not
// exist) is one line and exit 2, no script written.
TEST_F(NumericOptions, View) {
  EXPECT_TRUE(numeric_options("view").empty());
  const fs::path bad = dir_ / "no_results";
  fs::create_directories(bad);
  for (const fs::path& dir : {bad, dir_ / "missing"}) {
    const fs::path script = dir_ / "view.py";
    const ProcessOutcome o =
        run_cellbreak({"view", dir.string(), "-o", script.string()}, dir_ / "io", 10.0);
    EXPECT_EQ(o.exit_code, 2) << dir << ": " << o.err;
    EXPECT_TRUE(one_line(o.err)) << o.err;
    EXPECT_NE(o.err.find(dir.string() + ": "), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(script));
  }
}

}  // namespace
}  // namespace cellbreak::testing
