// `cellbreak dem` from the outside: bad input (invalid sample, negative time step,
// tolerance <= 0, unknown option, unknown law) gives a one-line error, a non-zero exit
// and no output directory; a short run writes result.json, curve.csv and the dump.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak::dem {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = 0;
  std::string err;
};

class DemCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* exe = std::getenv("CELLBREAK_EXE");
    if (exe == nullptr) GTEST_SKIP() << "CELLBREAK_EXE not set";
    exe_ = exe;
    dir_ = fs::temp_directory_path() /
           ("cellbreak_dem_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meshes::GeneratorParameters p;
    p.n_reference = 30;
    meshes::write_sample(meshes::generate_sample(p), dir_ / "s.json");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome run(const std::string& args) {
    const std::string cmd = exe_ + " dem " + args + " > " + (dir_ / "out.txt").string() + " 2> " +
                            (dir_ / "err.txt").string();
    const int raw = std::system(cmd.c_str());
    std::ifstream in(dir_ / "err.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    return {WEXITSTATUS(raw), ss.str()};
  }
  std::string sample() const { return (dir_ / "s.json").string(); }
  std::string out() const { return (dir_ / "out").string(); }

  std::string exe_;
  fs::path dir_;
};

void expect_one_line_error(const Outcome& o, const std::string& word) {
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find(word), std::string::npos) << o.err;
}

int lines(const std::string& s) {
  int n = 0;
  for (const char c : s) n += c == '\n';
  return n;
}

TEST_F(DemCli, NegativeTimeStep) {
  const Outcome o = run(sample() + " -o " + out() + " --time-step -1e-7");
  expect_one_line_error(o, "--time-step");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(lines(o.err), 1);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(DemCli, MoreThreadsThanSweepPartsIsRefused) {
  // The threads sweep the parts: two threads on one part would leave one idle, silently.
  const Outcome o = run(sample() + " -o " + out() + " --threads 2 --sweep-parts 1");
  expect_one_line_error(o, "--sweep-parts");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(lines(o.err), 1);
  EXPECT_FALSE(fs::exists(out()));
  EXPECT_EQ(run(sample() + " -o " + out() + " --threads 2 --sweep-parts 2 --dry-run").status, 0);
}

TEST_F(DemCli, ThreadsAloneChooseOnePartEach) {
  // --threads 2 alone is --threads 2 --sweep-parts 2, the parts recorded.
  const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string();
  ASSERT_EQ(run(sample() + " -o " + a + " --threads 2 --max-steps 30 -q").status, 0);
  ASSERT_EQ(run(sample() + " -o " + b + " --threads 2 --sweep-parts 2 --max-steps 30 -q").status,
            0);
  const nlohmann::json ra = nlohmann::json::parse(std::ifstream(fs::path(a) / "result.json"));
  const nlohmann::json rb = nlohmann::json::parse(std::ifstream(fs::path(b) / "result.json"));
  EXPECT_EQ(ra.at("solver_settings").at("sweep_parts").get<int>(), 2);
  EXPECT_EQ(ra, rb);
}

TEST_F(DemCli, NonPositiveTolerance) {
  const Outcome o = run(sample() + " -o " + out() + " --tolerance 0");
  expect_one_line_error(o, "tolerance");
  EXPECT_EQ(lines(o.err), 1);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(DemCli, AndersonSettingsOutOfRange) {
  for (const char* bad : {" --anderson-depth 17", " --anderson-depth -1", " --anderson-start 0",
                          " --anderson-depth 2.5"}) {
    const Outcome o = run(sample() + " -o " + out() + bad);
    expect_one_line_error(o, "anderson");
    EXPECT_EQ(o.status, 2) << bad;
    EXPECT_FALSE(fs::exists(out())) << bad;
  }
  EXPECT_EQ(run(sample() + " -o " + out() + " --acceleration anderson --anderson-depth 0 --dry-run")
                .status,
            0);
}

TEST_F(DemCli, AccelerationIsKnownAndAndersonSettingsNeedIt) {
  const Outcome unknown = run(sample() + " -o " + out() + " --acceleration momentum");
  expect_one_line_error(unknown, "momentum");
  EXPECT_EQ(unknown.status, 2);
  // The mixing's settings would be ignored by the default (conjugate) sweeps.
  for (const char* alone : {" --anderson-depth 3", " --acceleration none --anderson-start 5"}) {
    const Outcome o = run(sample() + " -o " + out() + alone);
    expect_one_line_error(o, "--acceleration anderson");
    EXPECT_EQ(o.status, 2) << alone;
    EXPECT_FALSE(fs::exists(out())) << alone;
  }
  for (const char* name : {"none", "anderson", "conjugate"}) {
    EXPECT_EQ(run(sample() + " -o " + out() + " --acceleration " + name + " --dry-run").status, 0)
        << name;
  }
}

TEST_F(DemCli, UnknownOption) {
  const Outcome o = run(sample() + " -o " + out() + " --bogus 3");
  expect_one_line_error(o, "bogus");
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(DemCli, UnknownLaw) {
  const Outcome o = run(sample() + " -o " + out() + " --law glue");
  expect_one_line_error(o, "glue");
  EXPECT_EQ(lines(o.err), 1);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(DemCli, InvalidSample) {
  std::ifstream in(sample());
  nlohmann::json j = nlohmann::json::parse(in);
  j["material"]["cn"] = -1.0;
  std::ofstream(dir_ / "bad.json") << j.dump();
  const Outcome o = run((dir_ / "bad.json").string() + " -o " + out());
  expect_one_line_error(o, "cn");
  EXPECT_EQ(lines(o.err), 1);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(DemCli, ShortRunWritesResultCurveAndDump) {
  const Outcome o =
      run(sample() + " -o " + out() + " --max-steps 20 --dump-local-problem 5 --tolerance 1e-6 -q");
  ASSERT_EQ(o.status, 0) << o.err;
  std::ifstream in(fs::path(out()) / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["method"], "dem");
  EXPECT_EQ(r["stop_reason"], "max-steps");
  EXPECT_EQ(r["peak"]["criterion"], "none");
  EXPECT_FALSE(r["peak"]["found"].get<bool>());
  EXPECT_EQ(r["solver_settings"]["nlgs_tolerance"], 1e-6);
  EXPECT_EQ(r["solver_settings"]["nlgs_acceleration"], "conjugate");
  EXPECT_EQ(r["solver_statistics"]["steps"], 20);
  EXPECT_TRUE(fs::exists(fs::path(out()) / "curve.csv"));
  std::ifstream dump(fs::path(out()) / "local_problem_5.txt");
  std::string first;
  std::getline(dump, first);
  EXPECT_EQ(first, "# cellbreak-dem-local-problem 4");
}

}  // namespace
}  // namespace cellbreak::dem
