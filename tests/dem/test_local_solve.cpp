// The local solves of each regime on hand-made W and free velocities, against solutions
// worked out by hand (W = [[2, 0.5], [0.5, 1]], det = 1.75); and the local-problem dump
// read back and solved again reproduces its own solution block bit for bit.
#include <gtest/gtest.h>

#include <cstdlib>

#include <sstream>
#include <string>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/dem/local_solve.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/dem/sweep_pool.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "dem_test_samples.hpp"

namespace cellbreak::dem {
namespace {

const LocalBlock kW = make_local_block(2.0, 0.5, 1.0);

void expect_impulse(const LocalImpulse& r, double r_n, double r_t, LocalRegime regime) {
  EXPECT_NEAR(r.r_n, r_n, 1e-12);
  EXPECT_NEAR(r.r_t, r_t, 1e-12);
  EXPECT_EQ(r.regime, regime);
}

TEST(LocalSolve, IntactBondSticks) {
  // r = -W^-1 uf, uf = (1, 0.5): W^-1 = [[1, -0.5], [-0.5, 2]] / 1.75 -> r = -(0.75, 0.5)/1.75
  expect_impulse(solve_plateau_bond(kW, 1.0, 0.5, 10.0, 10.0), -0.75 / 1.75, -0.5 / 1.75,
                 LocalRegime::kStick);
  // compression is unlimited: uf_n = -100 (closing fast), tiny caps
  const LocalImpulse r = solve_plateau_bond(kW, -100.0, 0.0, 1e-3, 1e3);
  expect_impulse(r, 100.0 / 1.75, -50.0 / 1.75, LocalRegime::kStick);
}

TEST(LocalSolve, BondYieldsInTension) {
  // opening uf = (4, 0): stick would need r_n = -4/1.75 < -cap_n = -1. At the cap r_n = -1,
  // u_t = 0 -> r_t = -(0 + 0.5 * -1)/1 = 0.5; u_n = 4 - 2 + 0.25 = 2.25 >= 0.
  const LocalImpulse r = solve_plateau_bond(kW, 4.0, 0.0, 1.0, 10.0);
  expect_impulse(r, -1.0, 0.5, LocalRegime::kOpening);
  expect_impulse(bond_yield_tension(kW, 4.0, 0.0, 1.0), -1.0, 0.5, LocalRegime::kOpening);
}

TEST(LocalSolve, BondYieldsInShear) {
  // sliding uf = (0, 3), cap_t = 1: stick r_t = -3*2/1.75 beyond the cap. At r_t = -1 (u_t > 0),
  // u_n = 0 -> r_n = -(0 + 0.5 * -1)/2 = 0.25; u_t = 3 + 0.125 - 1 = 2.125 > 0.
  const LocalImpulse r = solve_plateau_bond(kW, 0.0, 3.0, 10.0, 1.0);
  expect_impulse(r, 0.25, -1.0, LocalRegime::kSliding);
  expect_impulse(bond_yield_shear(kW, 0.0, -3.0, 1.0, -1.0), -0.25, 1.0, LocalRegime::kSliding);
}

TEST(LocalSolve, BondYieldsInBoth) {
  // uf = (5, 5), caps 1: r = (-1, -1); u = (5 - 2 - 0.5, 5 - 0.5 - 1) = (2.5, 3.5) both > 0.
  expect_impulse(solve_plateau_bond(kW, 5.0, 5.0, 1.0, 1.0), -1.0, -1.0,
                 LocalRegime::kOpeningSliding);
  expect_impulse(bond_yield_both(1.0, 2.0, -1.0), -1.0, 2.0, LocalRegime::kOpeningSliding);
}

TEST(LocalSolve, ContactSeparates) {
  expect_impulse(solve_coulomb_contact(kW, 0.1, -7.0, 0.4), 0.0, 0.0, LocalRegime::kOpening);
}

TEST(LocalSolve, ContactSticks) {
  // uf = (-1, -0.1): r = -W^-1 uf = (1 - 0.05, -0.5 + 0.2)/1.75 = (0.95, -0.3)/1.75; |r_t| < 0.4
  // r_n.
  expect_impulse(solve_coulomb_contact(kW, -1.0, -0.1, 0.4), 0.95 / 1.75, -0.3 / 1.75,
                 LocalRegime::kStick);
}

TEST(LocalSolve, ContactSlides) {
  // uf = (-1, 2), mu = 0.4, sliding with u_t > 0: r_t = -0.4 r_n, u_n = 0:
  // -1 + 2 r_n - 0.2 r_n = 0 -> r_n = 1/1.8; u_t = 2 + 0.5/1.8 - 0.4/1.8 > 0.
  const LocalImpulse r = solve_coulomb_contact(kW, -1.0, 2.0, 0.4);
  expect_impulse(r, 1.0 / 1.8, -0.4 / 1.8, LocalRegime::kSliding);
  // and the other way: uf = (-1, -2): r_t = +0.4 r_n: -1 + 2 r_n + 0.2 r_n = 0 -> r_n = 1/2.2
  expect_impulse(solve_coulomb_contact(kW, -1.0, -2.0, 0.4), 1.0 / 2.2, 0.4 / 2.2,
                 LocalRegime::kSliding);
}

TEST(LocalSolve, MohrBondIsAShiftedCone) {
  // Inside the cone: uf = (0.4, 0.1) -> stick r = -W^-1 uf = -(0.35, 0)/1.75 = (-0.2, 0), which
  // lies inside r_n >= -1, |r_t| <= r_n + 1.
  expect_impulse(solve_mohr_bond(kW, 0.4, 0.1, 1.0, 1.0), -0.2, 0.0, LocalRegime::kStick);
  // Opening beyond the cap: r_n = -cap_n exactly, r_t = 0 (the apex), regime opening.
  expect_impulse(solve_mohr_bond(kW, 10.0, 0.0, 1.0, 1.0), -1.0, 0.0, LocalRegime::kOpening);
  // Sliding at zero normal velocity: uf = (0, 10), cap 1, slope 0.5: shifted uf' = (-2, 9.5),
  // r_n' = 2/(2 - 0.25) with r_t = -0.5 r_n'; r_n = r_n' - 1.
  const double rn_shift = 2.0 / 1.75;
  expect_impulse(solve_mohr_bond(kW, 0.0, 10.0, 1.0, 0.5), rn_shift - 1.0, -0.5 * rn_shift,
                 LocalRegime::kSliding);
}

TEST(LocalSolve, DispatchFollowsTheRecordsLaw) {
  Interaction k;
  k.w = kW;
  k.cap_n = 1.0;
  k.cap_t = 10.0;
  k.mu = 0.4;
  k.law = PointLaw::kPlateauBond;
  expect_impulse(solve_local(k, 4.0, 0.0), -1.0, 0.5, LocalRegime::kOpening);
  k.law = PointLaw::kContact;
  expect_impulse(solve_local(k, 4.0, 0.0), 0.0, 0.0, LocalRegime::kOpening);
}

// Reading `dump` must throw InputError, and its message must contain `what`.
void expect_refused_naming(const std::string& dump, const std::string& what) {
  std::istringstream in(dump);
  try {
    read_local_problem(in, "dump");
    ADD_FAILURE() << "accepted a dump that should fail with '" << what << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(LocalProblemDump, SolvingADumpReproducesItsSolution) {
  SweepPool pool(2);
  for (const int parts : {1, 2, -2}) {  // -2: two parts solved on two threads
    std::istringstream in(testing::dump_of_a_loaded_step(std::abs(parts)));
    LocalProblem problem = read_local_problem(in, "dump");
    ASSERT_EQ(problem.solution.size(), problem.records.size());
    ASSERT_GT(problem.records.size(), 500u);
    EXPECT_EQ(problem.part_end.size(), static_cast<std::size_t>(std::abs(parts)));
    const NlgsStats stats = solve_local_problem(problem, parts < 0 ? &pool : nullptr);
    EXPECT_EQ(stats.iterations, problem.solution_stats.iterations);
    EXPECT_EQ(stats.residual, problem.solution_stats.residual);
    int differ = 0, not_stick = 0;
    for (std::size_t k = 0; k < problem.records.size(); ++k) {
      differ += problem.records[k].r_n != problem.solution[k].r_n ||
                problem.records[k].r_t != problem.solution[k].r_t ||
                problem.records[k].regime != problem.solution[k].regime;
      not_stick += problem.solution[k].regime != LocalRegime::kStick;
    }
    EXPECT_EQ(differ, 0) << parts << " parts";
    EXPECT_GT(stats.iterations, 1);
    std::printf("[ figures  ] dump with %d parts: %zu points, %d iterations, %d not sticking\n",
                parts, problem.records.size(), stats.iterations, not_stick);
  }
}

TEST(LocalProblemDump, TruncatedOrForeignFilesAreBadInput) {
  const std::string dump = testing::dump_of_a_loaded_step(1);
  std::istringstream truncated(dump.substr(0, dump.size() / 2));
  EXPECT_THROW(read_local_problem(truncated, "dump"), InputError);
  std::istringstream foreign("{\"format\": \"cellbreak-sample\"}\n");
  EXPECT_THROW(read_local_problem(foreign, "dump"), InputError);
  std::string bad = dump;
  bad.replace(bad.find("plateau_bond"), 12, "elastic_bond");
  std::istringstream unknown(bad);
  EXPECT_THROW(read_local_problem(unknown, "dump"), InputError);
}

TEST(LocalProblemDump, AVersion3DumpIsReadAsSolvedWithTheAndersonMixing) {
  // Version 3 had no acceleration: its dumps were solved with the Anderson mixing.
  const std::string dump = testing::dump_of_a_loaded_step(1);
  ASSERT_EQ(dump.rfind("# cellbreak-dem-local-problem 4\n", 0), 0u);
  std::istringstream v4(dump);
  EXPECT_EQ(read_local_problem(v4, "dump").nlgs.acceleration, NlgsAcceleration::kConjugate);
  std::string v3 = dump;
  v3.replace(0, 32, "# cellbreak-dem-local-problem 3\n");
  const std::size_t at = v3.find(" acceleration conjugate");
  ASSERT_NE(at, std::string::npos);
  v3.erase(at, 23);
  std::istringstream in3(v3);
  EXPECT_EQ(read_local_problem(in3, "dump").nlgs.acceleration, NlgsAcceleration::kAnderson);
  std::string unknown = dump;
  unknown.replace(unknown.find("acceleration conjugate"), 22, "acceleration momentumxx");
  expect_refused_naming(unknown, "momentumxx");
}

TEST(LocalProblemDump, PartsThatShareABodyAreBadInput) {
  // Part 0 cut down to the first point: the second point of the same bond, now in part 1,
  // has the same two cells.
  std::string dump = testing::dump_of_a_loaded_step(2);
  const std::size_t at = dump.find("\nparts 2 ") + 1;
  const std::size_t first_end = dump.find(' ', at + 8);
  dump.replace(at, first_end - at, "parts 2 1");
  expect_refused_naming(dump, "share body");
}

}  // namespace
}  // namespace cellbreak::dem
