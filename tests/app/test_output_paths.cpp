// Output paths and the file system (docs/cli.md, *Output paths* and *Run directories*):
//  - a run directory is owned by one run: a dem and a fem started into one directory a
//    moment apart (either first) end with exactly one run's files, the other refused with
//    exit 2 and one line (scripts/check-run-directory-race.sh repeats it 100 times);
//  - a bad output path (empty, a file, a directory where a file is wanted, under a file,
//    read-only) is exit 2, one line naming the option, nothing written, and --dry-run says
//    the same;
//  - a write that fails during a run (a full disk: the atomic writer's fault-injection hook,
//    or a small tmpfs where the test may mount one) is exit 3, one line naming the path and
//    the option, no temporary file left, no abort: dem, fem, sample, campaign, report.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cli_in_fork.hpp"

namespace cellbreak::testing {
namespace {

// The FEM cases need the `fem` subcommand, which a build without the FEM (the sanitizer
// preset) does not have.
#ifdef CELLBREAK_HAVE_FEM_COMMAND
constexpr bool kHaveFem = true;
#else
constexpr bool kHaveFem = false;
#endif

namespace fs = std::filesystem;

// `cellbreak ARGS` in a forked child with CELLBREAK_FAIL_WRITES=fail (empty: unset).
ProcessOutcome run_failing(const std::vector<std::string>& args, const std::string& fail,
                           const fs::path& scratch, double timeout = 60.0) {
  return run_forked(
      [&] {
        if (!fail.empty()) ::setenv("CELLBREAK_FAIL_WRITES", fail.c_str(), 1);
        std::vector<std::string> text{"cellbreak"};
        text.insert(text.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : text) argv.push_back(a.data());
        argv.push_back(nullptr);
        CLI::App app{"cellbreak"};
        return app::run_cli(app, static_cast<int>(text.size()), argv.data());
      },
      scratch, timeout);
}

// The real executable (the FEM module loads beside it), with the fault-injection hook.
ProcessOutcome run_exe(const std::vector<std::string>& args, const std::string& fail,
                       const fs::path& scratch, double timeout = 120.0) {
  std::vector<std::string> argv{cellbreak_executable()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_forked(
      [&] {
        if (!fail.empty()) ::setenv("CELLBREAK_FAIL_WRITES", fail.c_str(), 1);
        std::vector<char*> a;
        for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
        a.push_back(nullptr);
        ::execv(a[0], a.data());
        return 127;
      },
      scratch, timeout);
}

// Files under `root` whose name holds ".tmp." or the write probe's name: what a failed write
// must never leave.
std::vector<std::string> leftovers(const fs::path& root) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::exists(root, ec)) return found;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.starts_with(".cellbreak-write-test")) {
      found.push_back(it->path().string());
    }
  }
  return found;
}

// A 1 MiB tmpfs at `dir`, unmounted on destruction; mounted() false where mounting is not
// permitted (the tests that need it skip).
class SmallFileSystem {
 public:
  explicit SmallFileSystem(const fs::path& dir, const char* options = "size=1m") : dir_(dir) {
    fs::create_directories(dir);
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options) == 0;
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  // Fills the file system but for about `left` bytes.
  void fill(std::size_t left) const {
    const std::string block(4096, 'x');
    std::ofstream out(dir_ / "filler", std::ios::binary);
    for (int k = 0; k < 256 && out; ++k) out.write(block.data(), block.size());
    out.close();
    const auto size = fs::file_size(dir_ / "filler");
    fs::resize_file(dir_ / "filler", size > left ? size - left : 0);
  }
  void remount_read_only() const {
    ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr);
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

class OutputPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cellbreak_output_paths_" + std::to_string(::getpid()) + "_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    meshes::GeneratorParameters p;
    p.n_reference = 12;
    p.lloyd_iterations = 5;
    meshes::write_sample(meshes::generate_sample(p), dir_ / "s.json");
    std::ofstream(dir_ / "afile") << "x";
    fs::create_directories(dir_ / "adir");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  fs::path io() { return dir_ / ("io" + std::to_string(runs_++)); }
  std::string at(const char* name) const { return (dir_ / name).string(); }

  fs::path dir_;
  int runs_ = 0;
};

// A dem run into a result directory of its own (for compare's arguments).
void make_dem_result(const fs::path& sample, const fs::path& out, const fs::path& scratch) {
  ASSERT_EQ(run_cellbreak({"dem", sample.string(), "-o", out.string(), "--max-steps", "20", "-q"},
                          scratch, 60.0)
                .exit_code,
            0);
}

TEST_F(OutputPaths, BadOutputPathIsExitTwoNamingTheOptionAndDryRunAgrees) {
  make_dem_result(dir_ / "s.json", dir_ / "res", io());
  std::ofstream(dir_ / "c.json") << R"({"format": "cellbreak-campaign", "version": 1,
      "name": "t", "eta": [1], "configurations": 1, "theta_deg": [0], "n_reference": 12, "methods": ["dem"]})";
  fs::create_directories(dir_ / "camp");
  fs::copy_file(dir_ / "c.json", dir_ / "camp" / "campaign.json");
  struct Case {
    std::vector<std::string> args;
    std::string names;  // the option or argument the line must name
  };
  const std::string s = at("s.json"), res = at("res");
  const std::vector<Case> cases{
      {{"sample", "--cells", "12", "-o", ""}, "-o"},
      {{"sample", "--cells", "12", "-o", at("adir")}, "-o"},
      {{"sample", "--cells", "12", "-o", at("afile") + "/s.json"}, "-o"},
      {{"sample", "--cells", "12", "-o", at("s.vtp")}, "-o"},
      {{"dem", s, "-o", ""}, "-o"},
      {{"dem", s, "-o", at("afile")}, "-o"},
      {{"dem", s, "-o", at("afile") + "/out"}, "-o"},
      {{"fem", s, "-o", ""}, "-o"},
      {{"fem", s, "-o", at("afile")}, "-o"},
      {{"compare", res, res, "-o", at("adir")}, "-o"},
      {{"compare", res, res, "-o", ""}, "-o"},
      {{"compare", res, res, "--csv-dir", at("afile")}, "--csv-dir"},
      {{"compare", "", res}, "DEMDIR"},
      {{"compare", res, ""}, "FEMDIR"},
      {{"compare", at("afile"), res}, "DEMDIR"},
      {{"campaign", at("c.json"), "-o", ""}, "-o"},
      {{"campaign", at("c.json"), "-o", at("afile")}, "-o"},
      {{"campaign", at("c.json"), "-o", at("afile") + "/camp"}, "-o"},
      {{"validate", "-o", at("afile")}, "-o"},
      {{"report", ""}, "CAMPAIGN_DIR"},
      {{"report", at("camp"), "--results-page", at("afile")}, "--results-page"},
  };
  for (const Case& c : cases) {
    for (const bool dry : {true, false}) {
      std::vector<std::string> args = c.args;
      if (dry) args.push_back("--dry-run");
      if (args[0] == "fem" && (!kHaveFem || (!dry && cellbreak_executable().empty()))) continue;
      const ProcessOutcome o =
          args[0] == "fem" && !dry ? run_exe(args, "", io()) : run_cellbreak(args, io(), 60.0);
      std::string shown;
      for (const std::string& a : args) shown += "'" + a + "' ";
      EXPECT_EQ(o.exit_code, 2) << shown << o.err;
      EXPECT_TRUE(one_line(o.err)) << shown << o.err;
      EXPECT_NE(o.err.find(c.names), std::string::npos) << shown << o.err;
    }
  }
  // Nothing was written: the file is still a file, no directory appeared, no probe left.
  EXPECT_TRUE(fs::is_regular_file(dir_ / "afile"));
  EXPECT_TRUE(fs::is_empty(dir_ / "adir"));
  EXPECT_TRUE(leftovers(dir_).empty());
  EXPECT_FALSE(fs::exists(dir_ / "camp" / "report"));
}

TEST_F(OutputPaths, AlreadyFullOrReadOnlyFileSystemIsExitTwoAndLeavesNothing) {
  const SmallFileSystem small(dir_ / "full");
  if (!small.mounted()) GTEST_SKIP() << "mounting a tmpfs is not permitted here";
  small.fill(0);
  for (const bool dry : {true, false}) {
    std::vector<std::vector<std::string>> runs{
        {"sample", "--cells", "12", "-o", at("full") + "/new/s.json"},
        {"dem", at("s.json"), "-o", at("full") + "/dem"},
        {"fem", at("s.json"), "-o", at("full") + "/fem"},
        {"campaign", at("s.json"), "-o", at("full") + "/camp"},
    };
    for (auto& args : runs) {
      if (args[0] == "fem" && !kHaveFem) continue;
      if (dry) args.push_back("--dry-run");
      const ProcessOutcome o = run_cellbreak(args, io(), 60.0);
      if (args[0] == "campaign") {
        EXPECT_EQ(o.exit_code, 2);  // s.json is no campaign file: bad input either way
        continue;
      }
      EXPECT_EQ(o.exit_code, 2) << args[0] << (dry ? " --dry-run: " : ": ") << o.err;
      EXPECT_TRUE(one_line(o.err)) << o.err;
      EXPECT_NE(o.err.find("-o"), std::string::npos) << o.err;
    }
  }
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir_ / "full")) {
    entries.push_back(e.path().filename().string());
  }
  EXPECT_EQ(entries, std::vector<std::string>{"filler"});
  fs::remove(dir_ / "full" / "filler");
  small.remount_read_only();
  const ProcessOutcome ro = run_cellbreak({"dem", at("s.json"), "-o", at("full") + "/dem"}, io());
  EXPECT_EQ(ro.exit_code, 2) << ro.err;
  EXPECT_TRUE(one_line(ro.err)) << ro.err;
  const ProcessOutcome ro_dry =
      run_cellbreak({"dem", at("s.json"), "-o", at("full") + "/dem", "--dry-run"}, io());
  EXPECT_EQ(ro_dry.exit_code, 2) << ro_dry.err;
}

// A write that fails during the run: exit 3, one line naming the file and the option, no
// temporary file, the frames before it whole.
void expect_failed_write(const ProcessOutcome& o, const std::string& file,
                         const std::string& option, const fs::path& root) {
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_TRUE(one_line(o.err)) << o.err;
  EXPECT_NE(o.err.find(file), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("(" + option), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("No space left on device"), std::string::npos) << o.err;
  EXPECT_TRUE(leftovers(root).empty()) << leftovers(root).front();
}

TEST_F(OutputPaths, DiskFilledDuringTheRunIsExitThreeWithOneLine) {
  const std::string out = at("dem");
  const ProcessOutcome d = run_failing(
      {"dem", at("s.json"), "-o", out, "--max-steps", "20", "--output-every", "1", "-q"},
      "cells_0005.vtp", io());
  expect_failed_write(d, "cells_0005.vtp", "-o " + out, dir_);
  EXPECT_TRUE(fs::exists(dir_ / "dem" / "vtk" / "cells_0004.vtp"));
  EXPECT_FALSE(fs::exists(dir_ / "dem" / "result.json"));
  EXPECT_FALSE(fs::exists(dir_ / "dem" / ".cellbreak-owner"));  // the lock released

  const ProcessOutcome s =
      run_failing({"sample", "--cells", "12", "-o", at("new") + "/s.json"}, "s.vtp", io());
  expect_failed_write(s, "s.vtp", "-o " + at("new") + "/s.json", dir_);

  if (kHaveFem && !cellbreak_executable().empty()) {
    const ProcessOutcome f =
        run_exe({"fem", at("s.json"), "-o", at("fem"), "--output-every", "1", "--max-steps", "6"},
                "solution_0002.vtu", io());
    expect_failed_write(f, "solution_0002.vtu", "-o " + at("fem"), dir_);
  }
}

TEST_F(OutputPaths, SmallTmpfsFilledByADemRunIsExitThreeWithoutAbort) {
  const SmallFileSystem small(dir_ / "small");
  if (!small.mounted()) GTEST_SKIP() << "mounting a tmpfs is not permitted here";
  small.fill(96 * 1024);  // room for a few frames
  const std::string out = at("small") + "/dem";
  const ProcessOutcome o = run_cellbreak(
      {"dem", at("s.json"), "-o", out, "--max-steps", "400", "--output-every", "1", "-q"}, io(),
      120.0);
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_TRUE(one_line(o.err)) << o.err;
  EXPECT_NE(o.err.find("(-o " + out + ")"), std::string::npos) << o.err;
  EXPECT_TRUE(leftovers(dir_ / "small").empty());
}

// `cellbreak ARGS` started (not waited for), stdout and stderr to files in `scratch`.
pid_t start_exe(const std::vector<std::string>& args, const fs::path& scratch) {
  fs::create_directories(scratch);
  std::vector<std::string> argv{cellbreak_executable()};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open((scratch / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((scratch / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> a;
    for (const std::string& x : argv) a.push_back(const_cast<char*>(x.c_str()));
    a.push_back(nullptr);
    ::execv(a[0], a.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The issue's race: `fem s.json -o mix` and, a moment later, `dem s.json -o mix` (and the
// other way round). Exactly one runs; the other is refused with exit 2 and one line; the
// directory holds the winner's result and no file of the loser's method.
TEST_F(OutputPaths, FemAndDemIntoOneDirectoryAtOnceLoseNoData) {
  if (cellbreak_executable().empty()) GTEST_SKIP() << "CELLBREAK_EXE not set";
  if (!kHaveFem) GTEST_SKIP() << "this build has no fem subcommand";
  const std::vector<std::string> fem{"fem", at("s.json"), "--max-steps", "200"};
  const std::vector<std::string> dem{"dem", at("s.json"), "-q"};
  int trial = 0;
  for (const bool fem_first : {true, false}) {
    for (const double delay : {0.0, 0.05, 0.2}) {
      const fs::path out = dir_ / ("mix" + std::to_string(trial++));
      auto first = fem_first ? fem : dem, second = fem_first ? dem : fem;
      for (auto* args : {&first, &second}) args->insert(args->end(), {"-o", out.string()});
      const fs::path log = io();
      const pid_t a = start_exe(first, log / "a");
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      const pid_t b = start_exe(second, log / "b");
      const int ea = wait_exit(a), eb = wait_exit(b);
      const std::string what =
          std::string(fem_first ? "fem first" : "dem first") + ", delay " + std::to_string(delay);
      ASSERT_TRUE((ea == 0 && eb == 2) || (ea == 2 && eb == 0)) << what << ": " << ea << " " << eb;
      const bool a_won = ea == 0;
      const std::string loser_err = read_whole_file(log / (a_won ? "b" : "a") / "stderr.txt");
      EXPECT_TRUE(one_line(loser_err)) << what << ": " << loser_err;
      EXPECT_NE(loser_err.find("-o"), std::string::npos) << loser_err;
      const std::string winner = (a_won == fem_first) ? "fem" : "dem";
      const auto result = nlohmann::json::parse(read_whole_file(out / "result.json"));
      EXPECT_EQ(result["method"], winner) << what;
      for (const auto& e : fs::directory_iterator(out / "vtk")) {
        const std::string name = e.path().filename().string();
        const bool dem_file =
            name.starts_with("cells_") || name.starts_with("bonds_") || name == "dem.pvd";
        const bool fem_file = name.starts_with("solution_") || name == "fem.pvd";
        EXPECT_FALSE(winner == "fem" ? dem_file : fem_file) << what << ": " << name;
      }
      EXPECT_FALSE(fs::exists(out / ".cellbreak-owner")) << what;
    }
  }
}

}  // namespace
}  // namespace cellbreak::testing
