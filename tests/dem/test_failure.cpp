// The failure criterion (meshes/failure_monitor.hpp) on DEM runs: a split found at the
// rupture step of a single bond, a piece too small to count as a split, the mohr-brittle
// disk that used to re-jam after its first collapse, a starved NLGS whose unconverged
// steps are not failures, and the eta = 3, theta = 90 sample whose halves jammed.
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "dem_test_samples.hpp"
#include "strength_pins.hpp"

namespace cellbreak::dem {
namespace {

struct PullOutcome {
  int first_broken_step = -1;  // first step at which a bond was broken
  int failure_step = -1;
  meshes::FailureCriterion criterion = meshes::FailureCriterion::kNone;
  std::vector<double> fractions;
  std::vector<char> broken;  // per bond at the end
};

// Pulls cell 0 along -x with a force ramp (and `opposite` along +x on the last cell), feeding
// a FailureMonitor every step as the Brazilian run does, for `steps` steps.
PullOutcome pull(const meshes::Sample& sample, bool opposite, int steps) {
  Simulation sim(sample, testing::free_settings());
  const double rate = 1e6 * sample.bonds[0].length / 1e-4;  // Cn lc reached after 1e-4 s
  sim.add_load({.body = 0, .fx1 = -rate});
  if (opposite) sim.add_load({.body = static_cast<int>(sample.cells.size()) - 1, .fx1 = rate});
  meshes::FailureMonitor monitor(sample, {.split_fraction = 0.1, .steps_after_failure = 0});
  std::vector<char> cohesive(sample.bonds.size(), 1);
  PullOutcome out;
  for (int step = 0; step < steps; ++step) {
    sim.step();
    for (std::size_t k = 0; k < cohesive.size(); ++k) {
      cohesive[k] = sim.bond_broken(static_cast<int>(k)) ? 0 : 1;
      if (!cohesive[k] && out.first_broken_step < 0) out.first_broken_step = step;
    }
    const meshes::StepVerdict v = monitor.observe(
        {.step = step, .cohesive = &cohesive, .counts_for_strength = true, .strength_force = 0.0});
    if (v.failed_now) {
      out.failure_step = step;
      out.criterion = monitor.criterion();
      for (const meshes::Fragment& f : monitor.fragments().fragments()) {
        out.fractions.push_back(f.area / monitor.fragments().total_area());
      }
    }
  }
  for (char c : cohesive) out.broken.push_back(c ? 0 : 1);
  return out;
}

TEST(DemFailure, TwoCellsPulledApartSplitAtTheRuptureStep) {
  meshes::Sample s = cellbreak::testing::strip_sample({5e-3, 5e-3}, 5e-3);
  s.material.cn = s.material.ct = 1e6;
  const PullOutcome o = pull(s, true, 4000);
  ASSERT_GE(o.first_broken_step, 0) << "the bond never broke";
  EXPECT_EQ(o.failure_step, o.first_broken_step);
  EXPECT_EQ(o.criterion, meshes::FailureCriterion::kSplit);
  ASSERT_EQ(o.fractions.size(), 2u);
  EXPECT_NEAR(o.fractions[0], 0.5, 1e-12);
  EXPECT_NEAR(o.fractions[1], 0.5, 1e-12);
}

TEST(DemFailure, SmallEndCellPulledOffAStripIsNoSplit) {
  // Cell 0 holds 0.5 / 10.5 = 4.8 % of the area: below split_fraction = 0.1. Only cell 0 is
  // pulled, so bond 0 carries more than bond 1 (which only accelerates cell 2) and breaks
  // alone.
  meshes::Sample s = cellbreak::testing::strip_sample({0.5e-3, 5e-3, 5e-3}, 5e-3);
  s.material.cn = s.material.ct = 1e6;
  const PullOutcome o = pull(s, false, 4000);
  ASSERT_GE(o.first_broken_step, 0) << "no bond broke";
  EXPECT_EQ(o.broken, (std::vector<char>{1, 0}));
  EXPECT_EQ(o.failure_step, -1);
  EXPECT_EQ(o.criterion, meshes::FailureCriterion::kNone);
}

meshes::Sample generated(double eta, int configuration, double theta, int lloyd = -1) {
  meshes::GeneratorParameters p;
  p.eta = eta;
  p.configuration = configuration;
  p.theta_deg = theta;
  p.n_reference = 100;
  if (lloyd >= 0) p.lloyd_iterations = lloyd;
  return meshes::generate_sample(p);
}

struct DemRun {
  meshes::Result result;
  BrazilianRunInfo info;
};

DemRun run(const meshes::Sample& sample, BondLaw law, int max_iterations = 2000) {
  BrazilianSettings s = settings_from_sample(sample);
  s.simulation.law = law;
  s.simulation.nlgs.max_iterations = max_iterations;
  s.write_files = false;
  DemRun r;
  r.result = run_brazilian_test(sample, "generated", s, "", &r.info);
  return r;
}

// Configuration 1 used to lose equilibrium at sigma_c/Cn = 0.227, re-jam and climb to 61
// over 960 000 steps; it now fails where the disk does.
TEST(DemFailure, MohrBrittleConfigurationOneFailsLikeConfigurationZero) {
  const DemRun r0 = run(generated(1.0, 0, 0.0), BondLaw::kMohrBrittle);
  const DemRun r1 = run(generated(1.0, 1, 0.0), BondLaw::kMohrBrittle);
  for (const DemRun* r : {&r0, &r1}) {
    std::printf(
        "[ figures  ] mohr-brittle config %d: sigma_c/Cn = %.4f (%s at step %d), %lld "
        "steps, post-failure max %.4g N\n",
        r->result.sample.configuration, r->result.peak.sigma_c_over_cn,
        meshes::to_string(r->result.peak.criterion), r->result.peak.failure_step,
        static_cast<long long>(r->info.steps), r->result.peak.post_failure_max_force);
    ASSERT_TRUE(r->result.peak.found);
    EXPECT_GE(r->result.peak.sigma_c_over_cn, 0.1);
    EXPECT_LE(r->result.peak.sigma_c_over_cn, 0.4);
    // Pinned within the brittle law's spread on each sample (strength_pins.hpp).
    pins::expect_pinned(r->result.peak.sigma_c_over_cn,
                        r == &r0 ? pins::kMohrEta1 : pins::kMohrEta1Config1);
    // The run stops steps_after_failure = 200 steps after failure.
    EXPECT_EQ(r->info.steps, r->result.peak.failure_step + 201);
    EXPECT_LT(r->result.peak.step, r->result.peak.failure_step);
  }
  // Re-jammed, it ran 960 000 steps; it now splits within a few thousand (1 958 with the
  // hold of docs/dem.md "Failure", 1 212 before it).
  EXPECT_LT(r1.info.steps, 20000);
}

// The plateau test sample's plastic mechanisms (docs/dem.md "Failure"). At the default load
// rate the first one ends a run without the hold at sigma_c/Cn = 1.224, no bond broken,
// although the disk regains equilibrium ~100 steps later at that load; loaded 33 times
// slower (3e-6 Cn d per step) the same rule gives 1.437, so that first loss is the load
// rate's. Held, the load goes on to the strength that a run loaded ~3 times slower (3e-5,
// a fixed increment) also reaches with the hold: the held run must split within 3 % of it
// (the plateau law's solver-path spread with the hold, docs/measurements.md; measured 1.4457
// against 1.4579, -0.8 %). Each of the three is pinned too (strength_pins.hpp). The reference is
// a held run because without the hold the rate below which the first loss is not taken
// moves with the solver: 1e-5 gave 1.439 with plain sweeps, 1.218 with the Anderson mixing.
TEST(DemFailure, ContainedFlowIsHeldAndTheStrengthIsTheSlowLoadingOne) {
  const meshes::Sample sample = generated(1.0, 0, 0.0);
  BrazilianSettings s = settings_from_sample(sample);
  s.write_files = false;
  BrazilianSettings no_hold = s;
  no_hold.hold_steps = 0;
  BrazilianSettings slow = s;
  slow.load_increment = 3e-5;
  slow.max_load_increment = 0.0;  // a fixed increment
  const meshes::Result held = run_brazilian_test(sample, "generated", s, "");
  const meshes::Result fast = run_brazilian_test(sample, "generated", no_hold, "");
  const meshes::Result quasi_static = run_brazilian_test(sample, "generated", slow, "");
  for (const auto* r : {&held, &fast, &quasi_static}) {
    std::printf(
        "[ figures  ] hold %lld steps, increment %.0e: sigma_c/Cn = %.4f (%s), %lld holds\n",
        static_cast<long long>(r->solver_settings.at("hold_steps").get<int>()),
        r->solver_settings.at("load_increment").get<double>(), r->peak.sigma_c_over_cn,
        meshes::to_string(r->peak.criterion),
        static_cast<long long>(r->solver_statistics.at("equilibrium_holds").get<int>()));
    ASSERT_TRUE(r->peak.found);
  }
  EXPECT_EQ(fast.peak.criterion, meshes::FailureCriterion::kEquilibriumLost);
  EXPECT_EQ(fast.solver_statistics.at("broken_bonds_at_peak").get<int>(), 0);
  EXPECT_LT(fast.peak.sigma_c_over_cn, 0.9 * quasi_static.peak.sigma_c_over_cn);
  for (const auto* r : {&held, &quasi_static}) {
    EXPECT_GE(r->solver_statistics.at("equilibrium_holds").get<int>(), 1);
    EXPECT_EQ(r->peak.criterion, meshes::FailureCriterion::kSplit);
  }
  EXPECT_NEAR(held.peak.sigma_c_over_cn / quasi_static.peak.sigma_c_over_cn, 1.0, 0.03);
  // The held run's first loss is the run without the hold: the same path up to that step.
  const nlohmann::json& first = held.solver_statistics.at("first_loss");
  ASSERT_TRUE(first.is_object());
  EXPECT_DOUBLE_EQ(first.at("sigma_c_over_cn").get<double>(), fast.peak.sigma_c_over_cn);
  EXPECT_LT(first.at("step").get<int>(), held.peak.failure_step);
  EXPECT_EQ(fast.solver_statistics.at("first_loss").at("step").get<int>(), fast.peak.failure_step);
  pins::expect_pinned(held.peak.sigma_c_over_cn, pins::kPlateauEta1);
  pins::expect_pinned(fast.peak.sigma_c_over_cn, pins::kPlateauEta1NoHold);
  pins::expect_pinned(quasi_static.peak.sigma_c_over_cn, pins::kPlateauEta1Slow);
}

// With 3 NLGS iterations per step every step is unconverged: none of them may count as a
// loss of equilibrium, so the run can only fail by splitting.
TEST(DemFailure, StarvedNlgsDoesNotFailAtItsFirstUnconvergedStep) {
  const DemRun r = run(generated(1.0, 0, 0.0), BondLaw::kPlateau, 3);
  std::printf(
      "[ figures  ] starved NLGS: %lld of %lld steps unconverged (first %lld), %s at "
      "step %d, sigma_c/Cn = %.4f\n",
      static_cast<long long>(r.info.unconverged_steps), static_cast<long long>(r.info.steps),
      static_cast<long long>(r.info.first_unconverged_step),
      meshes::to_string(r.result.peak.criterion), r.result.peak.failure_step,
      r.result.peak.sigma_c_over_cn);
  ASSERT_GE(r.info.first_unconverged_step, 0);
  ASSERT_GT(r.info.unconverged_steps, r.info.steps / 2);
  EXPECT_NE(r.result.peak.failure_step, r.info.first_unconverged_step);
  EXPECT_EQ(r.result.peak.criterion, meshes::FailureCriterion::kSplit);
}

// The quick campaign's eta = 3, theta = 90 sample: its two halves jammed between the platens
// and the run spent its whole budget with "no failure"; now it fails and stops.
TEST(DemFailure, EtaThreeThetaNinetyFails) {
  const DemRun r = run(generated(3.0, 0, 90.0, 30), BondLaw::kPlateau);
  std::printf("[ figures  ] eta 3 theta 90: sigma_c/Cn = %.4f, %s at step %d, %lld steps\n",
              r.result.peak.sigma_c_over_cn, meshes::to_string(r.result.peak.criterion),
              r.result.peak.failure_step, static_cast<long long>(r.info.steps));
  ASSERT_TRUE(r.result.peak.found);
  EXPECT_EQ(r.result.stop_reason, meshes::StopReason::kFailed);
  EXPECT_LT(r.info.steps, 100000);
  pins::expect_pinned(r.result.peak.sigma_c_over_cn, pins::kPlateauEta3Theta90);
}

}  // namespace
}  // namespace cellbreak::dem
