// The fast NLGS (solve_nlgs, nlgs.hpp) against the plain reference (reference_nlgs.hpp) on the
// local problem of a loaded step of the N0 = 100 disk, both laws. With no acceleration and one
// part it is the reference compiled again: the same impulses, regimes, body velocities,
// iterations and residual, bit for bit, with the baseline copy of the sweep and with the AVX2
// one. With two parts (on two threads) and no acceleration the sweep order is still the
// records' order, so after the same number of sweeps the bits are the same too. The accelerated
// solves take other paths to the same solution: converged tightly, their body velocities
// (unique, unlike the impulses of the hyperstatic disk) agree with the reference's to a run's
// NLGS tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "cellbreak/dem/reference_nlgs.hpp"
#include "cellbreak/dem/sweep_pool.hpp"
#include "dem_test_samples.hpp"

namespace cellbreak::dem {
namespace {

// The dump's problem with its warm start applied to the free velocities (as a run does before
// its NLGS, Simulation::solve_records).
LocalProblem warm_started_problem(int sweep_parts, BondLaw law) {
  std::istringstream in(testing::dump_of_a_loaded_step(sweep_parts, law));
  LocalProblem problem = read_local_problem(in, "dump");
  for (const Interaction& k : problem.records) {
    if (k.active && (k.r_n != 0.0 || k.r_t != 0.0)) apply_impulse(k, k.r_n, k.r_t, problem.bodies);
  }
  return problem;
}

// Records and bodies of two solves of one problem differ in no bit (regimes included).
void expect_same_bits(const LocalProblem& a, const LocalProblem& b, const std::string& what) {
  ASSERT_EQ(a.records.size(), b.records.size());
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  int differ = 0;
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    differ += a.records[k].r_n != b.records[k].r_n || a.records[k].r_t != b.records[k].r_t ||
              a.records[k].regime != b.records[k].regime;
  }
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    differ += a.bodies[i].vx != b.bodies[i].vx || a.bodies[i].vy != b.bodies[i].vy ||
              a.bodies[i].omega != b.bodies[i].omega;
  }
  EXPECT_EQ(differ, 0) << what;
}

TEST(ReferenceNlgs, FastSolverWithoutAccelerationOnOnePartIsTheReferenceBitForBit) {
  for (const BondLaw law : {BondLaw::kPlateau, BondLaw::kMohrBrittle}) {
    const LocalProblem problem = warm_started_problem(1, law);
    ASSERT_TRUE(problem.part_end.empty() || problem.part_end.size() == 1);
    NlgsSettings settings = problem.nlgs;
    settings.acceleration = NlgsAcceleration::kNone;
    LocalProblem reference = problem;
    const NlgsStats expected = solve_nlgs_reference(reference.records, reference.bodies, settings);
    ASSERT_GT(expected.iterations, 1);
    for (const bool baseline : {true, false}) {
      settings.baseline_instructions = baseline;
      LocalProblem fast = problem;
      const NlgsStats stats = solve_nlgs(fast.records, fast.bodies, {}, settings);
      const std::string what = std::string(to_string(law)) + (baseline ? ", baseline" : ", avx2");
      EXPECT_EQ(stats.iterations, expected.iterations) << what;
      EXPECT_EQ(stats.residual, expected.residual) << what;
      EXPECT_EQ(stats.converged, expected.converged) << what;
      EXPECT_EQ(stats.local_solves, expected.local_solves) << what;
      expect_same_bits(fast, reference, what);
    }
    std::printf("[ figures  ] %s: %zu points, %d plain sweeps to %.0e\n", to_string(law),
                problem.records.size(), expected.iterations, settings.tolerance);
  }
}

TEST(ReferenceNlgs, TwoPartsOnTwoThreadsSweepTheRecordsInTheReferenceOrder) {
  // The parts share no body, so sweeping them concurrently and then the tail is the
  // reference's sweep of the records in order; only the residual's sums are added part by
  // part. A tolerance of zero makes both run the same 40 sweeps.
  SweepPool pool(2);
  const LocalProblem problem = warm_started_problem(2, BondLaw::kPlateau);
  ASSERT_EQ(problem.part_end.size(), 2u);
  NlgsSettings settings = problem.nlgs;
  settings.acceleration = NlgsAcceleration::kNone;
  settings.tolerance = 0.0;
  settings.max_iterations = 40;
  LocalProblem reference = problem, fast = problem;
  const NlgsStats expected = solve_nlgs_reference(reference.records, reference.bodies, settings);
  const NlgsStats stats =
      solve_nlgs(fast.records, fast.bodies, fast.part_end, settings, &pool, nullptr);
  EXPECT_EQ(stats.iterations, 40);
  EXPECT_EQ(expected.iterations, 40);
  EXPECT_NEAR(stats.residual, expected.residual, 1e-12 * expected.residual);
  expect_same_bits(fast, reference, "two parts, two threads");
}

TEST(ReferenceNlgs, AcceleratedSolvesReachTheReferenceVelocities) {
  // All converged to 1e-9 (plain sweeps: about 7 000); the body velocities of each solve
  // against the reference's, relative to the largest free body speed of the problem (the
  // solution is at rest to round-off, so its own speeds are no scale). The tolerance bounds the
  // change per sweep, not the distance to the solution, so the paths end apart: measured 9e-7
  // of the free speed with the Anderson mixing, 4e-8 with the conjugate sweeps, 0 plain. The
  // bound is a run's NLGS tolerance, 1e-5.
  SweepPool pool(2);
  for (const int parts : {1, 2}) {
    const LocalProblem problem = warm_started_problem(parts, BondLaw::kPlateau);
    std::istringstream in(testing::dump_of_a_loaded_step(parts, BondLaw::kPlateau));
    double scale = 0.0;  // the largest free speed
    for (const SweepBody& b : read_local_problem(in, "dump").bodies) {
      scale = std::max({scale, std::abs(b.vx), std::abs(b.vy)});
    }
    ASSERT_GT(scale, 0.0);
    NlgsSettings settings = problem.nlgs;
    settings.tolerance = 1e-9;
    settings.max_iterations = 100000;
    LocalProblem reference = problem;
    const NlgsStats expected = solve_nlgs_reference(reference.records, reference.bodies, settings);
    ASSERT_TRUE(expected.converged);
    for (const NlgsAcceleration acceleration :
         {NlgsAcceleration::kNone, NlgsAcceleration::kConjugate, NlgsAcceleration::kAnderson}) {
      settings.acceleration = acceleration;
      LocalProblem fast = problem;
      const NlgsStats stats =
          solve_nlgs(fast.records, fast.bodies, fast.part_end, settings, &pool, nullptr);
      ASSERT_TRUE(stats.converged) << to_string(acceleration) << ", " << parts << " parts";
      double worst = 0.0;
      for (std::size_t i = 0; i < fast.bodies.size(); ++i) {
        worst = std::max({worst, std::abs(fast.bodies[i].vx - reference.bodies[i].vx),
                          std::abs(fast.bodies[i].vy - reference.bodies[i].vy)});
      }
      std::printf(
          "[ figures  ] %s, %d parts: %d sweeps (reference %d), velocities within %.2g of the "
          "free speed\n",
          to_string(acceleration), parts, stats.iterations, expected.iterations, worst / scale);
      EXPECT_LT(worst, 1e-5 * scale) << to_string(acceleration) << ", " << parts << " parts";
    }
  }
}

}  // namespace
}  // namespace cellbreak::dem
