// install_directory: how a directory two ranks build from one sample arrives whole, once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cellbreak/compare/campaign_layout.hpp"

namespace fs = std::filesystem;
using cellbreak::compare::install_directory;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("cellbreak_layout_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path made_with(const fs::path& dir, const std::string& file, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / file) << text;
  return dir;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(InstallDirectory, MovesIntoAnEmptyPlace) {
  const fs::path d = scratch("empty");
  install_directory(made_with(d / "made", "result.json", "A"), d / "limit", "result.json");
  EXPECT_EQ(text_of(d / "limit" / "result.json"), "A");
  EXPECT_FALSE(fs::exists(d / "made"));
}

TEST(InstallDirectory, AFinishedRivalStaysAndTheLaterOneIsDropped) {
  const fs::path d = scratch("rival");
  made_with(d / "limit", "result.json", "first");
  install_directory(made_with(d / "made", "result.json", "second"), d / "limit", "result.json");
  EXPECT_EQ(text_of(d / "limit" / "result.json"), "first");
  EXPECT_FALSE(fs::exists(d / "made"));
}

TEST(InstallDirectory, AFailedAttemptGivesWayToAFinishedOne) {
  const fs::path d = scratch("failed");
  made_with(d / "limit", "stderr.log", "LP failed");
  install_directory(made_with(d / "made", "result.json", "A"), d / "limit", "result.json");
  EXPECT_EQ(text_of(d / "limit" / "result.json"), "A");
  EXPECT_FALSE(fs::exists(d / "limit" / "stderr.log"));
  // And a failed one never replaces a finished one.
  install_directory(made_with(d / "made", "stderr.log", "B"), d / "limit", "result.json");
  EXPECT_EQ(text_of(d / "limit" / "result.json"), "A");
}

// Two ranks racing on one sample (what the campaign test with OMPI ranks hit under the
// sanitizers: the second rename met the first one's directory, and the sample failed).
TEST(InstallDirectory, TwoRivalsAtOnceNeverFailAndLeaveOneWholeDirectory) {
  const fs::path d = scratch("race");
  for (int trial = 0; trial < 200; ++trial) {
    const fs::path target = d / ("limit" + std::to_string(trial));
    std::vector<std::thread> rivals;
    std::vector<int> failures(2, 0);
    for (int r = 0; r < 2; ++r) {
      rivals.emplace_back([&, r] {
        const fs::path made =
            made_with(d / ("made" + std::to_string(trial) + "_" + std::to_string(r)), "result.json",
                      "same bytes");
        try {
          install_directory(made, target, "result.json");
        } catch (const std::exception&) {
          failures[r] = 1;
        }
      });
    }
    for (auto& t : rivals) t.join();
    EXPECT_EQ(failures[0] + failures[1], 0) << trial;
    EXPECT_EQ(text_of(target / "result.json"), "same bytes") << trial;
  }
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().filename().string().rfind("made", 0) == 0) left.push_back(e.path().string());
  }
  EXPECT_TRUE(left.empty()) << left.front();
  fs::remove_all(d.parent_path());
}
