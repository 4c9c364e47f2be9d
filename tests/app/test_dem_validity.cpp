// The DEM's quasi-static validity of the settings (docs/dem.md, *Validity of the settings*):
// a time step that does not resolve a bond's opening to rupture in 10 steps, or a fine load
// increment above 1e-3 Cn d per step, is refused before the run (exit 2, one line naming the
// option or the sample field, nothing written). The bound on h is checked against its closed
// form for the sample: h_max = sqrt(2 (Gc/Cn) m / (Cn l)) / 10, with m the mean cell mass
// and l the mean bond length; just below it passes, just above it is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cli_in_fork.hpp"

namespace cellbreak::testing {
namespace {

namespace fs = std::filesystem;

class DemValidity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cellbreak_dem_validity_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meshes::GeneratorParameters p;
    p.n_reference = 12;
    p.lloyd_iterations = 5;
    sample_ = meshes::generate_sample(p);
    meshes::write_sample(sample_, dir_ / "s.json");
  }
  void TearDown() override { fs::remove_all(dir_); }
  ProcessOutcome dem(const std::vector<std::string>& extra, bool dry = true) {
    std::vector<std::string> args{"dem", (dir_ / "s.json").string(), "-o", out().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    if (dry) args.push_back("--dry-run");
    return run_cellbreak(args, dir_ / ("io" + std::to_string(runs_++)), 30.0);
  }
  fs::path out() const { return dir_ / "out"; }
  double h_max() const {
    double l = 0.0;
    for (const auto& b : sample_.bonds) l += b.length;
    l /= static_cast<double>(sample_.bonds.size());
    const auto& m = sample_.material;
    const double d = sample_.diameter;
    const double mass =
        m.density * std::numbers::pi * d * d / 4.0 / static_cast<double>(sample_.cells.size());
    return std::sqrt(2.0 * (2.0 * m.gamma / m.cn) * mass / (m.cn * l)) / 10.0;
  }

  meshes::Sample sample_;
  fs::path dir_;
  int runs_ = 0;
};

TEST_F(DemValidity, TimeStepBoundIsTheClosedFormOne) {
  ASSERT_GT(h_max(), sample_.loading.time_step);  // the default passes
  EXPECT_EQ(dem({}).exit_code, 0);
  EXPECT_EQ(dem({"--time-step", fmt::format("{:.17g}", h_max() * 0.99)}).exit_code, 0);
  const ProcessOutcome above = dem({"--time-step", fmt::format("{:.17g}", h_max() * 1.01)});
  EXPECT_EQ(above.exit_code, 2) << above.err;
  EXPECT_TRUE(one_line(above.err)) << above.err;
  EXPECT_NE(above.err.find("--time-step"), std::string::npos) << above.err;
  EXPECT_NE(above.err.find("quasi-static"), std::string::npos) << above.err;
}

TEST_F(DemValidity, TheIssuesTimeStepAndACoarseIncrementAreRefusedAndWriteNothing) {
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--time-step", "0.01"},
        std::vector<std::string>{"--load-increment", "0.0011"}}) {
    for (const bool dry : {true, false}) {
      const ProcessOutcome o = dem(extra, dry);
      EXPECT_EQ(o.exit_code, 2) << extra[0] << ": " << o.err;
      EXPECT_TRUE(one_line(o.err)) << o.err;
      EXPECT_NE(o.err.find(extra[0]), std::string::npos) << o.err;
      EXPECT_FALSE(fs::exists(out()));
    }
  }
  EXPECT_EQ(dem({"--load-increment", "0.001"}).exit_code, 0);
}

TEST_F(DemValidity, TheSamplesOwnTimeStepIsNamedByItsField) {
  sample_.loading.time_step = 0.01;
  meshes::write_sample(sample_, dir_ / "s.json");
  const ProcessOutcome o = dem({});
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("loading.time_step"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace cellbreak::testing
