// `cellbreak limit` from the outside: the DEM's strength on the eta = 1, N0 = 100 test sample
// against the limit load of the contacts it recorded at Fc and of the initial contacts, and the
// bad-input contract (exit 2, one line, nothing written).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/limit_result.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cli_process.hpp"

namespace cellbreak::limit {
namespace {

namespace fs = std::filesystem;
using testing::cellbreak_executable;
using testing::one_line;
using testing::ProcessOutcome;
using testing::run_process;

// Per process: ctest runs the tests of this file in parallel, each making its own test run.
fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("cellbreak_limit_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The process's scratch directory goes at the end unless a test failed (then it is evidence).
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(scratch("x").parent_path());
  }
};
[[maybe_unused]] const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(
    std::make_unique<ScratchCleanup>().release());  // gtest owns it

ProcessOutcome cellbreak(std::vector<std::string> args, const fs::path& dir,
                         double timeout = 120.0) {
  args.insert(args.begin(), cellbreak_executable());
  return run_process(args, dir / "process", timeout);
}

// The test sample and its DEM run, made once for the suite.
struct TestRun {
  fs::path dir;
  fs::path sample;
  fs::path dem;
};

const TestRun& test_run() {
  static const TestRun run = [] {
    TestRun r;
    r.dir = scratch("run");
    r.sample = r.dir / "s.json";
    r.dem = r.dir / "dem";
    const ProcessOutcome s = cellbreak(
        {"sample", "--eta", "1", "--config", "0", "--cells", "100", "-o", r.sample}, r.dir);
    EXPECT_EQ(s.exit_code, 0) << s.err;
    const ProcessOutcome d =
        cellbreak({"dem", r.sample, "-o", r.dem, "--output-every", "0"}, r.dir);
    EXPECT_EQ(d.exit_code, 0) << d.err;
    return r;
  }();
  return run;
}

// The limit load of a contact set is exact (an LP vertex): these figures move only when the
// contact set or the LP changes. Contacts: the DEM's at Fc (3: one more bottom vertex, 1.7 um
// above the lowest, has touched) and the initial ones (2).
// The two LP paths (interior point, dual simplex) agree to 1e-9 on them; the pins
// allow CLP's feasibility tolerance, 1e-9 of Cn d.
constexpr double kLimitWithDemContacts = 1.4379779337;  // sigma_c / Cn
constexpr double kLimitWithInitialContacts = 1.2176265508;
// With the broken state's friction joined in (--bond-states intact-or-broken): the two paths
// measured 2.6722663354 and 2.6722663357 (the interior point stops at its gap).
constexpr double kLimitAnyStateWithInitialContacts = 2.6722663356;

struct LimitOfRun {
  meshes::Result dem;
  meshes::LimitResult limit;
};

LimitOfRun dem_and_its_limit(const fs::path& dem_dir, const std::string& name) {
  const TestRun& run = test_run();
  const fs::path out = run.dir / name;
  const ProcessOutcome a =
      cellbreak({"limit", run.sample, "--contacts", dem_dir, "-o", out}, run.dir);
  EXPECT_EQ(a.exit_code, 0) << a.err;
  return {meshes::read_result(dem_dir / "result.json"),
          meshes::read_limit_result(out / "result.json")};
}

TEST(LimitCli, DemStrengthSitsAtTheLimitLoadOfItsOwnContacts) {
  ASSERT_FALSE(cellbreak_executable().empty());
  const TestRun& run = test_run();
  const LimitOfRun own = dem_and_its_limit(run.dem, "limit_dem");
  const fs::path initial = run.dir / "limit_initial";
  const ProcessOutcome b = cellbreak({"limit", run.sample, "-o", initial}, run.dir);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const meshes::LimitResult with_initial = meshes::read_limit_result(initial / "result.json");
  ASSERT_EQ(own.limit.status, "optimal");
  ASSERT_EQ(with_initial.status, "optimal");
  EXPECT_EQ(own.limit.contact_source, "result");
  EXPECT_EQ(with_initial.contact_source, "initial");
  EXPECT_EQ(own.limit.fingerprint, own.dem.sample.fingerprint);
  EXPECT_EQ(own.limit.contacts.size(), 3u);
  EXPECT_EQ(with_initial.contacts.size(), 2u);
  EXPECT_NEAR(own.limit.sigma_c_over_cn, kLimitWithDemContacts, 1e-8);
  EXPECT_NEAR(with_initial.sigma_c_over_cn, kLimitWithInitialContacts, 1e-8);
  // The mechanism for ParaView: the interfaces file with the methods' arrays, one segment per
  // bond point, beside a .pvd; some points move at a cap.
  const fs::path vtk = run.dir / "limit_dem" / "vtk";
  EXPECT_TRUE(fs::exists(vtk / "limit.pvd"));
  const std::string vtp = testing::read_whole_file(vtk / "interfaces_0000.vtp");
  for (const char* name : {"Name=\"state\"", "Name=\"f_n\"", "Name=\"f_t\"", "Name=\"w/Gc\""}) {
    EXPECT_NE(vtp.find(name), std::string::npos) << name;
  }
  EXPECT_GT(own.limit.opening_points + own.limit.sliding_points, 0);
  // The mechanism's dissipation at unit platen speed is the limit load (LP duality).
  EXPECT_NEAR(own.limit.dissipation / own.limit.force, 1.0, 1e-6);
  const double ratio = own.dem.peak.force / own.limit.force;
  std::printf(
      "[ figures  ] DEM sigma_c/Cn %.5f (%s), limit with its %zu contacts %.5f (ratio "
      "%.5f), with the %zu initial contacts %.5f\n",
      own.dem.peak.sigma_c_over_cn, meshes::to_string(own.dem.peak.criterion),
      own.limit.contacts.size(), own.limit.sigma_c_over_cn, ratio, with_initial.contacts.size(),
      with_initial.sigma_c_over_cn);
  // The disk fails by a plastic mechanism (it splits after the mechanism formed), so the DEM
  // carries its limit load, plus what the 2 % equilibrium window lets a flowing mechanism's
  // inertia add to the reaction (docs/limit.md, "What the referee says"). Measured over seven
  // solver paths (default 1.0054; 2 sweep parts 1.0055; tolerance 1e-6, fixed increment, two
  // sweep streams 1.0262-1.0265; no hold 1.0054 against its own 2-contact limit): the bound
  // is that spread's top, 1.0265, rounded up to 1.03. Below 1 only by the LP's round-off.
  EXPECT_GE(ratio, 0.999);
  EXPECT_LE(ratio, 1.03);
}

TEST(LimitCli, DemConvergesToTheLimitLoadAsTheEquilibriumWindowCloses) {
  ASSERT_FALSE(cellbreak_executable().empty());
  const TestRun& run = test_run();
  const fs::path dem = run.dir / "dem_window";
  const ProcessOutcome d = cellbreak(
      {"dem", run.sample, "-o", dem, "--output-every", "0", "--equilibrium-tolerance", "0.002"},
      run.dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const LimitOfRun r = dem_and_its_limit(dem, "limit_window");
  const double ratio = r.dem.peak.force / r.limit.force;
  std::printf("[ figures  ] equilibrium tolerance 0.2 %%: DEM / limit = %.6f\n", ratio);
  // Measured 1.00035 (the chord rung of the ladder: 1.00072 at the same window): the DEM sits on
  // its limit load within the window, 0.5 % here.
  EXPECT_GE(ratio, 0.999);
  EXPECT_LE(ratio, 1.005);
}

// The bound whatever breaks: each bond point may also be a broken Coulomb contact (mu 0.4 of
// the default material). On the test disk it stays finite and is far above the intact limit
// (measured 2.67227 against 1.21763 with the two initial contacts).
TEST(LimitCli, BondStatesIntactOrBrokenBoundsTheIntactLimitFromAbove) {
  ASSERT_FALSE(cellbreak_executable().empty());
  const TestRun& run = test_run();
  const fs::path any = run.dir / "limit_any_state";
  const ProcessOutcome o =
      cellbreak({"limit", run.sample, "--bond-states", "intact-or-broken", "-o", any}, run.dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const meshes::LimitResult r = meshes::read_limit_result(any / "result.json");
  EXPECT_TRUE(r.broken_friction);
  ASSERT_EQ(r.status, "optimal");
  std::printf("[ figures  ] intact-or-broken limit sigma_c/Cn %.5f (intact %.5f)\n",
              r.sigma_c_over_cn, kLimitWithInitialContacts);
  EXPECT_GT(r.sigma_c_over_cn, kLimitWithInitialContacts);
  EXPECT_NEAR(r.sigma_c_over_cn, kLimitAnyStateWithInitialContacts, 1e-6);
  EXPECT_NEAR(r.dissipation / r.force, 1.0, 1e-6);
}

TEST(LimitCli, BadInputIsOneLineAndExitTwo) {
  ASSERT_FALSE(cellbreak_executable().empty());
  const TestRun& run = test_run();
  const fs::path dir = scratch("bad");
  nlohmann::json doc;
  {
    std::ifstream in(run.dem / "result.json");
    in >> doc;
  }
  auto write_variant = [&](const std::string& name, const nlohmann::json& j) {
    const fs::path p = dir / name;
    std::ofstream(p) << j.dump(2);
    return p;
  };
  // A contact at a vertex that is not on the boundary of its cell: the first vertex of the
  // cell that is not listed as touching (an interior one for the N0 = 100 disk's cells).
  nlohmann::json interior = doc;
  ASSERT_FALSE(interior["platen_contacts"].empty());
  interior["platen_contacts"][0]["vertex"] = 0;
  nlohmann::json empty = doc;
  empty["platen_contacts"] = nlohmann::json::array();
  const fs::path p_interior = write_variant("interior.json", interior);
  const fs::path p_empty = write_variant("empty.json", empty);
  // A sample without bonds: the 4-gon disk as one cell.
  meshes::Sample one_cell;
  const double r = 0.5 * one_cell.diameter;
  one_cell.vertices = {{0, -r}, {r, 0}, {0, r}, {-r, 0}};
  one_cell.cells = {{0, 1, 2, 3}};
  one_cell.generation.boundary_segments = 4;
  one_cell.generation.n_cells = 1;
  const fs::path p_one = dir / "one_cell.json";
  meshes::write_sample(one_cell, p_one);
  for (const auto& [args, what] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"limit", run.sample, "--contacts", p_interior, "-o", dir / "o1"}, "boundary vertex"},
           {{"limit", run.sample, "--contacts", p_empty, "-o", dir / "o2"}, "empty"},
           {{"limit", run.sample, "--contacts", dir / "none", "-o", dir / "o3"}, "none"},
           {{"limit", p_one, "-o", dir / "o6"}, "bond"},
           {{"limit", run.sample, "--contact-gap", "-1", "-o", dir / "o4"}, "--contact-gap"},
           {{"limit", run.sample, "--contacts", run.dem, "--contact-gap", "1e-6", "-o", dir / "o5"},
            "--contact"},
           {{"limit", run.sample, "--bond-states", "broken", "-o", dir / "o7"}, "--bond-states"}}) {
    const ProcessOutcome o = cellbreak(args, dir);
    EXPECT_EQ(o.exit_code, 2) << what << ": " << o.err;
    EXPECT_TRUE(one_line(o.err)) << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
  }
  for (const char* out : {"o1", "o2", "o3", "o4", "o5", "o6", "o7"})
    EXPECT_FALSE(fs::exists(dir / out)) << out;
}

}  // namespace
}  // namespace cellbreak::limit
