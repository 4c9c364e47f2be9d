// Rigid grains (--grains rigid: every grain's displacement a rigid motion, the E/Cn -> infinity
// member of the model; docs/fem.md "Rigid grains"): one interface between two rigid grains
// (Cn L, Ct L, Gc L), the verification ladder within 0.1 % of its hand values, the test
// sample's strength against the interface penalty, and 2 MPI ranks repeating the serial run.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../meshes/generated_samples.hpp"
#include "../support/csv_rows.hpp"
#include "../support/ladder_fem.hpp"
#include "../support/ladder_samples.hpp"
#include "../support/shell_command.hpp"
#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak::fem {
namespace {

namespace fs = std::filesystem;
using testing::Command;
using testing::run;

FemParameters rigid(const std::string& integration = "implicit") {
  FemParameters p;
  p.grains = "rigid";
  p.integration = integration;
  p.output_every = 0;
  return p;
}

std::vector<meshes::Vec2> ramp(meshes::Vec2 to, int n) {
  std::vector<meshes::Vec2> path;
  for (int i = 1; i <= n; ++i) path.push_back({to.x * i / n, to.y * i / n});
  return path;
}

// Both grains are held by their edges, so the whole motion is the interface's jump: the
// peak is the law's cap times L and the work to rupture Gc L.
TEST(RigidGrains, TwoGrainsPullAndShearCarryCnLAndCtL) {
  TwoGrainSetup s;
  s.parameters = rigid();
  const double delta_c = 2 * s.material.gamma / s.material.cn;
  for (const bool shear : {false, true}) {
    const auto states = run_two_grain_path(
        s, ramp(shear ? meshes::Vec2{1.3 * delta_c, 0} : meshes::Vec2{0, 1.3 * delta_c}, 260));
    double peak = 0.0, work = 0.0, u0 = 0.0, f0 = 0.0;
    for (const auto& st : states) {
      const double u = shear ? st.imposed.x : st.imposed.y;
      const double f = shear ? st.force.x : st.force.y;
      peak = std::max(peak, f);
      work += 0.5 * (f + f0) * (u - u0);
      u0 = u;
      f0 = f;
    }
    ASSERT_TRUE(states.back().converged);
    const double cap = (shear ? s.material.ct : s.material.cn) * s.side;
    const double gcl = 2 * s.material.gamma * s.side;
    std::printf("[ figures  ] two rigid grains, %s: peak %.6f cap L, work %.6f Gc L\n",
                shear ? "shear" : "tension", peak / cap, work / gcl);
    EXPECT_NEAR(peak / cap, 1.0, 1e-3);
    EXPECT_NEAR(work / gcl, 1.0, 0.01);  // trapezoid over 260 steps
    EXPECT_EQ(states.back().broken_points, states.back().points);
  }
}

TEST(RigidGrains, LadderColumnInTensionAndShear) {
  meshes::Material m;
  m.ct = 0.5 * m.cn;
  const double side = 1e-3;
  const auto tension =
      testing::fem_column_limit(testing::FemColumnLoading::kTension, side, m, rigid());
  const auto shear = testing::fem_column_limit(testing::FemColumnLoading::kShear, side, m, rigid());
  std::printf("[ figures  ] rigid column: tension %.6f Cn L, shear %.6f Ct L\n",
              tension.limit / (m.cn * side), shear.limit / (m.ct * side));
  EXPECT_TRUE(tension.converged);
  EXPECT_TRUE(shear.converged);
  EXPECT_NEAR(tension.limit / (m.cn * side), 1.0, 1e-3);
  EXPECT_NEAR(shear.limit / (m.ct * side), 1.0, 1e-3);
}

TEST(RigidGrains, LadderDiamondCutByAChordFailsAtItsShearCap) {
  const meshes::Sample s = testing::diamond_chord_sample();
  const double hand = testing::diamond_chord_strength(s);  // 5/3 Ct d
  FemParameters p = rigid("implex-corrected");
  p.max_steps = 1500;
  const meshes::Result r = run_brazilian(s, p, {}, "ladder");
  std::printf("[ figures  ] rigid diamond chord: Fc %.6f x (5/3) Ct d (%s, %d steps)\n",
              r.peak.force / hand, meshes::to_string(r.stop_reason),
              r.solver_statistics.at("load_steps").get<int>());
  EXPECT_NEAR(r.peak.force / hand, 1.0, 1e-3);
}

// The eta = 1, N0 = 100 test sample with rigid grains at n = 160 (the corrected
// integration): the interface penalty K is the only compliance left, and its default
// (1e4 Cn^2/Gc) is stiff enough that 10 K moves Fc by 0.09 % (measured: sigma_c/Cn 1.4352 and
// 1.4365; 1e3 Cn^2/Gc gave 1.3075, docs/fem.md "Rigid grains").
TEST(RigidGrains, TestSampleStrengthHardlyMovesWithTenTimesThePenalty) {
  const auto& sample = testing::generated_sample(100, 1.0);
  FemParameters p = rigid("implex-corrected");
  p.steps_to_peak = 160;
  const meshes::Result k = run_brazilian(sample, p, {}, "generated");
  p.interface_stiffness = 10 * k.solver_settings.at("interface_stiffness").get<double>();
  const meshes::Result k10 = run_brazilian(sample, p, {}, "generated");
  std::printf(
      "[ figures  ] rigid grains, test sample: sigma_c/Cn %.4f (K), %.4f (10 K), %+.3f %%\n",
      k.peak.sigma_c_over_cn, k10.peak.sigma_c_over_cn, 100 * (k10.peak.force / k.peak.force - 1));
  ASSERT_EQ(k.stop_reason, meshes::StopReason::kFailed);
  ASSERT_EQ(k10.stop_reason, meshes::StopReason::kFailed);
  EXPECT_NEAR(k10.peak.force / k.peak.force, 1.0, 0.005);
  EXPECT_NEAR(k.peak.sigma_c_over_cn, 1.4352, 0.005);  // pinned; n = 320 gives 1.4352 too
}

fs::path fresh_directory(const std::string& name) {
  return testing::fresh_directory("cellbreak_rigid_test_", name);
}

// The reduced path (the terms assembled on the grains' unknowns) against its reference, the
// projected path (assembled in the full dof space through deal.II's face values, then
// projected), on the test sample at n = 160 through the peak: the same curve to round-off
// until the first rupture (measured: 1.4e-9 relative, the Newton tolerance's scale; the
// first bond breaks at row 450, after the peak), the same steps, and the same peak
// (measured: the same to every printed digit, 0 relative, at the same step).
TEST(RigidGrains, ReducedPathFollowsTheProjectedReference) {
  const fs::path dir = fresh_directory("reduced");
  const auto& sample = testing::generated_sample(100, 1.0);
  FemParameters p = rigid("implex-corrected");
  p.steps_to_peak = 160;
  const meshes::Result reduced = run_brazilian(sample, p, dir / "reduced", "generated");
  p.rigid_assembly = "projected";
  const meshes::Result projected = run_brazilian(sample, p, dir / "projected", "generated");
  const auto a = cellbreak::testing::read_csv_rows(dir / "reduced" / "curve.csv");
  const auto b = cellbreak::testing::read_csv_rows(dir / "projected" / "curve.csv");
  ASSERT_EQ(a.size(), b.size());
  double largest = 0.0;  // force, platen displacement, platen work before the first rupture
  std::size_t intact = 0;
  for (; intact < a.size() && a[intact][4] == 0.0 && b[intact][4] == 0.0; ++intact)
    for (const std::size_t c : {1u, 2u, 6u})
      if (b[intact][c] != 0.0)
        largest = std::max(largest, std::abs(a[intact][c] / b[intact][c] - 1));
  const double peak = reduced.peak.force / projected.peak.force - 1;
  std::printf(
      "[ figures  ] rigid grains, reduced vs projected: %zu rows before the first rupture "
      "within %.2e, peak %+.2e (steps %d, %d)\n",
      intact, largest, peak, reduced.peak.step, projected.peak.step);
  EXPECT_GT(intact, 300u);  // measured 450
  EXPECT_LT(largest, 1e-8);
  EXPECT_EQ(reduced.peak.step, projected.peak.step);
  EXPECT_LT(std::abs(peak), 1e-9);
  EXPECT_EQ(reduced.solver_statistics.at("load_steps").get<int>(),
            projected.solver_statistics.at("load_steps").get<int>());
  EXPECT_EQ(reduced.solver_settings.at("rigid_assembly").get<std::string>(), "reduced");
}

// The projection and its solve are made on rank 0 in the canonical dof order, so 2 ranks
// repeat the serial curve bit for bit (the first 120 load steps: the first yields and
// ruptures, the corrector's cuts; the whole run is checked in docs/fem.md).
TEST(RigidGrains, MpiTwoRanksRepeatTheSerialRun) {
  const char* exe = std::getenv("CELLBREAK_EXE");
  ASSERT_NE(exe, nullptr);
  if (run("command -v mpirun").status != 0) GTEST_SKIP() << "mpirun not installed";
  const fs::path dir = fresh_directory("mpi");
  meshes::write_sample(testing::generated_sample(100, 1.0), dir / "s.json");
  const std::string args = " fem " + (dir / "s.json").string() +
                           " --grains rigid --steps-to-peak 160 --max-steps 120 --output-every 0";
  const Command serial = run(std::string(exe) + args + " -o " + (dir / "serial").string());
  ASSERT_EQ(serial.status, 0) << serial.output;
  const char* path = std::getenv("PATH");
  const Command parallel = run(
      "env -i PATH='" + std::string(path != nullptr ? path : "/usr/bin:/bin") +
      "' OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
      std::string(exe) + args + " -o " + (dir / "mpi").string());
  ASSERT_EQ(parallel.status, 0) << parallel.output;
  const auto a = cellbreak::testing::read_csv_rows(dir / "serial" / "curve.csv");
  const auto b = cellbreak::testing::read_csv_rows(dir / "mpi" / "curve.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "curve row " << i;
  const meshes::Result rp = meshes::read_result(dir / "mpi" / "result.json");
  EXPECT_EQ(rp.solver_statistics.at("mpi_ranks").get<int>(), 2);
  EXPECT_EQ(rp.solver_settings.at("grains").get<std::string>(), "rigid");
}

}  // namespace
}  // namespace cellbreak::fem
