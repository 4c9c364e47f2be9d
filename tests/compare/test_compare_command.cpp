// `cellbreak compare DEMDIR FEMDIR` through the real executable (CELLBREAK_EXE) on
// synthetic runs (synthetic_result.hpp): a sensible pair is compared; every pair or option
// that makes no sense is refused with exit status 2, one line naming the argument or the
// field, and nothing written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/child_process.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "synthetic_result.hpp"

namespace cellbreak::compare {
namespace {

namespace fs = std::filesystem;

std::string cellbreak_exe() {
  const char* e = std::getenv("CELLBREAK_EXE");
  return e != nullptr ? e : "";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

meshes::Sample small_sample(double theta_deg) {
  meshes::GeneratorParameters p;
  p.eta = 1;
  p.theta_deg = theta_deg;
  p.n_reference = 24;
  p.lloyd_iterations = 5;
  p.boundary_segments = 32;
  return meshes::generate_sample(p);
}

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (cellbreak_exe().empty()) GTEST_SKIP() << "CELLBREAK_EXE not set";
    root_ = fs::temp_directory_path() / ("cellbreak_compare_command_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    write_runs("a", small_sample(0));
    write_runs("b", small_sample(30));
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  void write_runs(const std::string& name, const meshes::Sample& sample) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    meshes::write_sample(sample, dir / "sample.json");
    testing::write_synthetic_run(sample, dir / "sample.json", "dem", 1.0, dir / "dem");
    testing::write_synthetic_run(sample, dir / "sample.json", "fem", 1.05, dir / "fem");
  }
  // A copy of run `from` changed by `edit`, in directory `to`.
  fs::path edited(const std::string& from, const std::string& to,
                  const std::function<void(meshes::Result&)>& edit) {
    meshes::Result r = meshes::read_result(root_ / from / "result.json");
    edit(r);
    fs::create_directories(root_ / to);
    meshes::write_result(r, root_ / to / "result.json");
    return root_ / to;
  }
  ChildOutcome compare(const std::vector<std::string>& args) {
    std::vector<std::string> argv{cellbreak_exe(), "compare"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_child_process(argv, root_ / "stdout.txt", root_ / "stderr.txt", 120);
  }
  // Exit status 2, one line on stderr holding `expected`, no output file.
  void expect_refused(std::vector<std::string> args, const std::string& expected) {
    const fs::path out = root_ / "refused.json";
    args.insert(args.end(), {"-o", out.string()});
    const ChildOutcome o = compare(args);
    EXPECT_EQ(o.exit_code, 2) << expected;
    const std::string err = read_text(root_ / "stderr.txt");
    EXPECT_NE(err.find(expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(fs::exists(out)) << expected;
  }
  std::string dir(const std::string& name) { return (root_ / name).string(); }
  fs::path root_;
};

TEST_F(CompareCommand, ASensiblePairIsCompared) {
  const fs::path out = root_ / "cmp.json";
  const ChildOutcome o = compare({dir("a/dem"), dir("a/fem"), "-o", out.string()});
  EXPECT_EQ(o.exit_code, 0) << read_text(root_ / "stderr.txt");
  const auto j = nlohmann::json::parse(read_text(out));
  EXPECT_NEAR(j["strength_ratio"].get<double>(), 1.05, 1e-12);
  EXPECT_TRUE(j["all_passed"].get<bool>());
  // A ratio outside a tightened tolerance is a failed verdict (1), not bad input.
  EXPECT_EQ(compare({dir("a/dem"), dir("a/fem"), "--tolerance-ratio", "0.01"}).exit_code, 1);
}

TEST_F(CompareCommand, NonsensicalPairsAreRefused) {
  expect_refused({dir("a/dem"), dir("a/dem")}, "FEMDIR " + dir("a/dem") + ": the same directory");
  expect_refused({dir("a/dem"), dir("a/dem/.")}, "the same directory as DEMDIR");
  expect_refused({dir("a/fem"), dir("a/dem")},
                 "DEMDIR " + dir("a/fem") + "/result.json: method: 'fem', expected 'dem'");
  expect_refused({dir("a/dem"), dir("b/dem")},
                 "FEMDIR " + dir("b/dem") + "/result.json: method: 'dem', expected 'fem'");
  expect_refused({dir("a/dem"), dir("b/fem")},
                 "FEMDIR " + dir("b/fem") + "/result.json: sample.fingerprint: ");
  const auto no_cn = edited("a/fem", "no_cn", [](meshes::Result& r) { r.sample.material.cn = 0; });
  expect_refused({dir("a/dem"), no_cn.string()}, "sample.material.cn: 0 (must be finite and > 0)");
  const auto no_bonds = edited("a/dem", "no_bonds", [](meshes::Result& r) { r.bonds.clear(); });
  expect_refused({no_bonds.string(), dir("a/fem")},
                 "DEMDIR " + no_bonds.string() + "/result.json: bonds: empty");
  expect_refused({dir("a/dem"), dir("missing")}, "result.json");
}

TEST_F(CompareCommand, NumericOptionsAreRangeChecked) {
  const std::string a = dir("a/dem"), b = dir("a/fem");
  expect_refused({a, b, "--tolerance-ratio", "nan"},
                 "--tolerance-ratio: must be in [0, 1] (got nan)");
  expect_refused({a, b, "--tolerance-ratio", "-0.1"},
                 "--tolerance-ratio: must be in [0, 1] (got -0.1)");
  expect_refused({a, b, "--tolerance-hiramatsu", "inf"},
                 "--tolerance-hiramatsu: must be in [0, 1] (got inf)");
  expect_refused({a, b, "--bin-width", "0.00018"},
                 "--bin-width: must be in [0.1, 45] (got 0.00018)");
  // In the range but not dividing 180 degrees.
  expect_refused({a, b, "--bin-width", "7"}, "--bin-width: 7 deg gives 25.7143 bins");
  expect_refused({a, b, "--bin-width", "nan"}, "--bin-width: must be in [0.1, 45] (got nan)");
  EXPECT_EQ(compare({a, b, "--bin-width", "0.1"}).exit_code, 0);
}

TEST(CampaignCommand, ThreadCountIsRangeChecked) {
  if (cellbreak_exe().empty()) GTEST_SKIP() << "CELLBREAK_EXE not set";
  const fs::path dir =
      fs::temp_directory_path() / ("cellbreak_campaign_j_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const char* j : {"0", "-3", "5000"}) {
    const ChildOutcome o = run_child_process(
        {cellbreak_exe(), "campaign", "--preset", "quick", "-o", (dir / "out").string(), "-j", j},
        dir / "stdout.txt", dir / "stderr.txt", 60);
    EXPECT_EQ(o.exit_code, 2) << j;
    EXPECT_NE(read_text(dir / "stderr.txt")
                  .find("--jobs: must be an integer in [1, 1024] (got " + std::string(j) + ")"),
              std::string::npos)
        << read_text(dir / "stderr.txt");
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

// `cellbreak view` on a finished pair: the script opens both series (absolute paths), the
// Threshold on state, colours by fragment_id and jumps to t / t_c = 1; on one run, that run.
TEST_F(CompareCommand, ViewWritesAParaViewScriptOfBothSeries) {
  const fs::path script = root_ / "view.py";
  const ChildOutcome o =
      run_child_process({cellbreak_exe(), "view", dir("a"), "-o", script.string()},
                        root_ / "stdout.txt", root_ / "stderr.txt", 60);
  ASSERT_EQ(o.exit_code, 0) << read_text(root_ / "stderr.txt");
  const std::string py = read_text(script);
  const std::string dem = fs::absolute(root_ / "a/dem/vtk/run.pvd").lexically_normal().string();
  const std::string fem = fs::absolute(root_ / "a/fem/vtk/run.pvd").lexically_normal().string();
  EXPECT_NE(py.find("('dem', '" + dem + "', 3.0000000000000001e-05)"), std::string::npos) << py;
  EXPECT_NE(py.find("('fem', '" + fem + "', 2)"), std::string::npos) << py;
  EXPECT_NE(py.find("Threshold("), std::string::npos);
  EXPECT_NE(py.find("t.Scalars = ['CELLS', 'state']"), std::string::npos);
  EXPECT_NE(py.find("'fragment_id'"), std::string::npos);
  EXPECT_NE(py.find("AddCameraLink("), std::string::npos);
  EXPECT_NE(py.find("scene.AnimationTime = 1.0"), std::string::npos);
  const ChildOutcome one =
      run_child_process({cellbreak_exe(), "view", dir("a/fem"), "-o", script.string()},
                        root_ / "stdout.txt", root_ / "stderr.txt", 60);
  ASSERT_EQ(one.exit_code, 0);
  EXPECT_EQ(read_text(script).find(dem), std::string::npos);
  EXPECT_NE(read_text(script).find(fem), std::string::npos);
}

}  // namespace
}  // namespace cellbreak::compare
