// A run directory is owned by one run (docs/cli.md): a re-run of the same method on the
// same sample replaces the earlier run's files (no stale VTK frame survives); a run of
// another sample into it is refused with exit 2 and one line unless --overwrite; an
// unwritable -o is bad input (exit 2), not a raw filesystem error. The exit-status table
// of docs/cli.md lists exactly the statuses 0..3.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cli_in_fork.hpp"

namespace cellbreak::testing {
namespace {

namespace fs = std::filesystem;

class RunDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cellbreak_run_directory_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meshes::GeneratorParameters p;
    p.n_reference = 12;
    p.lloyd_iterations = 5;
    meshes::write_sample(meshes::generate_sample(p), dir_ / "a.json");
    p.configuration = 1;
    meshes::write_sample(meshes::generate_sample(p), dir_ / "b.json");
  }
  void TearDown() override { fs::remove_all(dir_); }

  ProcessOutcome dem(const std::string& sample, const std::vector<std::string>& extra) {
    std::vector<std::string> args{
        "dem", (dir_ / sample).string(), "-o", out().string(), "--max-steps", "30", "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cellbreak(args, dir_ / ("io" + std::to_string(runs_++)), 60.0);
  }
  fs::path out() const { return dir_ / "out"; }
  int vtk_files() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(out() / "vtk")) n += e.is_regular_file();
    return n;
  }

  fs::path dir_;
  int runs_ = 0;
};

TEST_F(RunDirectory, ReRunOfTheSameSampleLeavesNoFrameOfTheEarlierRun) {
  ASSERT_EQ(dem("a.json", {"--output-every", "5"}).exit_code, 0);
  const int many = vtk_files();
  ASSERT_GT(many, 4);
  ASSERT_EQ(dem("a.json", {"--output-every", "0"}).exit_code, 0);
  EXPECT_LT(vtk_files(), many);
}

TEST_F(RunDirectory, AnotherSampleIsRefusedUnlessOverwrite) {
  ASSERT_EQ(dem("a.json", {}).exit_code, 0);
  const std::string before = read_whole_file(out() / "result.json");
  const ProcessOutcome refused = dem("b.json", {});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(one_line(refused.err)) << refused.err;
  EXPECT_NE(refused.err.find("-o"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--overwrite"), std::string::npos) << refused.err;
  EXPECT_EQ(read_whole_file(out() / "result.json"), before);
  const ProcessOutcome replaced = dem("b.json", {"--overwrite"});
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_NE(read_whole_file(out() / "result.json"), before);
}

TEST_F(RunDirectory, UnfinishedRunIsRefused) {
  fs::create_directories(out() / "vtk");
  std::ofstream(out() / "vtk" / "cells_0000.vtp") << "x";
  const ProcessOutcome o = dem("a.json", {});
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_TRUE(one_line(o.err)) << o.err;
  EXPECT_FALSE(fs::exists(out() / "result.json"));
}

TEST_F(RunDirectory, UnwritableOutputIsBadInput) {
  std::ofstream(dir_ / "file") << "x";
  const ProcessOutcome o = run_cellbreak(
      {"dem", (dir_ / "a.json").string(), "-o", (dir_ / "file" / "out").string()}, dir_ / "io");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_TRUE(one_line(o.err)) << o.err;
  EXPECT_NE(o.err.find("-o"), std::string::npos) << o.err;
  const ProcessOutcome s = run_cellbreak(
      {"sample", "--cells", "12", "-o", (dir_ / "file" / "s.json").string()}, dir_ / "io2");
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_TRUE(one_line(s.err)) << s.err;
}

// The documented table holds exactly 0, 1, 2, 3; 0 and 2 are produced here (3 by the
// solvers' non-finite tests, 1 by the campaign verdict test).
TEST(ExitStatus, DocumentedTableAndBadInputIsTwo) {
  const std::string doc = read_whole_file(fs::path(CELLBREAK_SOURCE_DIR) / "docs/cli.md");
  for (const char* row : {"| 0 |", "| 1 |", "| 2 |", "| 3 |"}) {
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
  EXPECT_EQ(doc.find("| 4 |"), std::string::npos);
  const fs::path scratch = fs::temp_directory_path() / "cellbreak_exit_status";
  EXPECT_EQ(run_cellbreak({"sample", "--dry-run"}, scratch).exit_code, 0);
  EXPECT_EQ(run_cellbreak({"sample", "--bogus"}, scratch).exit_code, 2);
  EXPECT_EQ(run_cellbreak({"sample", "--cells=nan"}, scratch).exit_code, 2);
  EXPECT_EQ(run_cellbreak({"dem", "/nonexistent.json"}, scratch).exit_code, 2);
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace cellbreak::testing
