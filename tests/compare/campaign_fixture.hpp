// The campaign tests' shared pieces: the real `cellbreak` (CELLBREAK_EXE), a tiny campaign
// whose solver steps are the deterministic compare_fake_solver (FAKE_SOLVER), scratch
// directories, and the fixture that skips without the executable. Tests only.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_runner.hpp"
#include "cellbreak/compare/child_process.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare::campaign_testing {

namespace fs = std::filesystem;
using nlohmann::json;

inline std::string cellbreak_exe() {
  const char* e = std::getenv("CELLBREAK_EXE");
  return e != nullptr ? e : "";
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("cellbreak_compare_test_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

// A tiny campaign: eta {1, 2}, theta {0, 45, 90}, one configuration, N0 = 24.
inline json tiny_campaign(double sleep_s = 0.0) {
  const std::vector<std::string> dem_args{"--strength-factor", "1", "--sleep",
                                          std::to_string(sleep_s)};
  const std::vector<std::string> fem_args{"--strength-factor", "1.05", "--sleep",
                                          std::to_string(sleep_s)};
  return {{"format", "cellbreak-campaign"},
          {"version", 1},
          {"name", "tiny"},
          {"eta", {1, 2}},
          {"configurations", 1},
          {"theta_deg", {0, 45, 90}},
          {"n_reference", 24},
          {"lloyd_iterations", 5},
          {"boundary_segments", 32},
          {"methods", {"dem", "fem"}},
          {"commands",
           {{"dem", {{"executable", FAKE_SOLVER}, {"args", dem_args}}},
            {"fem", {{"executable", FAKE_SOLVER}, {"args", fem_args}}}}}};
}

// The tiny campaign at eta 2 and theta 0, 90, with the rigid-grain FEM.
inline json tiny_rigid_campaign() {
  json j = tiny_campaign();
  j["eta"] = {2};
  j["theta_deg"] = {0, 90};
  j["fem_rigid"] = true;
  return j;
}

// The campaign file `j` (read as "bad.json") is refused with a line naming the file and `field`.
inline void expect_input_error(const json& j, const std::string& field) {
  try {
    (void)campaign_from_json(j, "bad.json");
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

inline fs::path write_campaign(const fs::path& dir, const json& j) {
  fs::create_directories(dir);
  const fs::path file = dir / "campaign_in.json";
  std::ofstream(file) << j.dump(2);
  return file;
}

inline ChildOutcome run_cellbreak(const std::vector<std::string>& args, const fs::path& log_dir) {
  std::vector<std::string> argv{cellbreak_exe()};
  argv.insert(argv.end(), args.begin(), args.end());
  fs::create_directories(log_dir);
  return run_child_process(argv, log_dir / "stdout.txt", log_dir / "stderr.txt", 300);
}

// The done markers under `root`, counted while a campaign may be renaming and removing its
// job directories: a walk that meets a directory renamed under it (the campaign's
// NAME.partial -> NAME) is started again, never an exception. That exception, from this
// poll of the killed-campaign test, was the test's flakiness.
inline int count_done(const fs::path& root) {
  for (int attempt = 0;; ++attempt) {
    try {
      int n = 0;
      if (!fs::exists(root)) return 0;
      for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.path().filename() == kDoneMarker) ++n;
      }
      return n;
    } catch (const fs::filesystem_error&) {
      if (attempt == 100) throw;
    }
  }
}

class Campaign : public ::testing::Test {
 protected:
  void SetUp() override {
    if (cellbreak_exe().empty()) GTEST_SKIP() << "CELLBREAK_EXE not set";
  }
  // Keep the directories of a failed test for inspection.
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(fresh_dir("x").parent_path());
  }
};

}  // namespace cellbreak::compare::campaign_testing
