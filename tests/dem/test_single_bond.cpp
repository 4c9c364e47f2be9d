// Two square cells bonded along one edge of length lc, loaded by ramped forces: the
// plateau law's closed forms (peak Cn lc or Ct lc, opening at rupture 2 gamma / Cn,
// dissipated 2 gamma lc, no force after rupture) and the mohr-brittle law's (breaks at
// Cn lc in tension, Ct lc in shear, Ct lc + (Ct/Cn) N under compression N, then mu N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "dem_test_samples.hpp"

namespace cellbreak::dem {
namespace {

constexpr double kSide = 5e-3;  // lc, m

// Force on cell 1 by cell 0 (bond points and, after rupture, detected contacts) in the
// bond frame n = +x, t = +y: f_n > 0 compression.
void bond_force(const Simulation& sim, double& f_n, double& f_t) {
  f_n = f_t = 0.0;
  for (const Interaction& k : sim.interactions()) {
    if (!k.active || k.a > 1 || k.b > 1) continue;
    const double sign = k.b == 1 ? 1.0 : -1.0;  // r acts on b
    const double h = sim.settings().time_step;
    f_n += sign * (k.r_n * k.nx - k.r_t * k.ny) / h;
    f_t += sign * (k.r_n * k.ny + k.r_t * k.nx) / h;
  }
}

// Mean relative displacement of the bond's two material point pairs (cell 1 minus cell 0).
meshes::Vec2 bond_opening(const Simulation& sim) {
  const Bodies& b = sim.bodies();
  meshes::Vec2 d{0, 0};
  for (int end = 0; end < 2; ++end) {
    const BondPointState& p = sim.bond_points()[end];
    const meshes::Vec2 pi =
        to_world(b.x[0], b.y[0], std::cos(b.angle[0]), std::sin(b.angle[0]), p.local_i);
    const meshes::Vec2 pj =
        to_world(b.x[1], b.y[1], std::cos(b.angle[1]), std::sin(b.angle[1]), p.local_j);
    d = d + 0.5 * (pj - pi);
  }
  return d;
}

struct RampResult {
  double peak_tension = 0.0;  // max of -f_n
  double peak_shear = 0.0;    // max of |f_t|
  double opening_at_rupture = -1.0;
  double slide_at_rupture = -1.0;
  double applied_at_rupture = -1.0;
  double dissipated_at_rupture = -1.0;
  double max_force_after = 0.0;
  double last_force_after = 0.0;  // |f| three steps after rupture
  double dissipated_final = 0.0;
};

// Ramps a pull of rate `rate` (N/s) from f_start in direction `dir` (0: x, tension;
// 1: y, shear) plus a constant compression `squeeze` along x; runs `after` steps past rupture.
RampResult run_ramp(BondLaw law, int dir, double f_start, double rate, double squeeze,
                    int after = 200) {
  const meshes::Sample sample = testing::two_squares(kSide);
  Simulation sim(sample, testing::free_settings(law));
  ExternalLoad l0{.body = 0}, l1{.body = 1};
  if (dir == 0) {
    l0.fx0 = -f_start;
    l0.fx1 = -rate;
    l1.fx0 = f_start;
    l1.fx1 = rate;
  } else {
    // opposite shear forces plus the moments -F L / 2 that make the bond's moment zero
    l0.fy0 = -f_start;
    l0.fy1 = -rate;
    l1.fy0 = f_start;
    l1.fy1 = rate;
    l0.m0 = l1.m0 = -0.5 * f_start * kSide;
    l0.m1 = l1.m1 = -0.5 * rate * kSide;
  }
  l0.fx0 += squeeze;
  l1.fx0 -= squeeze;
  sim.add_load(l0);
  sim.add_load(l1);
  RampResult r;
  int since = -1;
  for (int step = 0; step < 400000 && (since < 0 || since < after); ++step) {
    sim.step();
    double f_n, f_t;
    bond_force(sim, f_n, f_t);
    const bool broken = sim.bond_broken(0);
    if (since < 0) {
      r.peak_tension = std::max(r.peak_tension, -f_n);
      r.peak_shear = std::max(r.peak_shear, std::abs(f_t));
    }
    if (broken && since < 0) {
      since = 0;
      const meshes::Vec2 d = bond_opening(sim);
      r.opening_at_rupture = d.x;
      r.slide_at_rupture = d.y;
      double fx, fy, m;
      sim.load_at(1, sim.time() - 0.5 * sim.settings().time_step, fx, fy, m);
      r.applied_at_rupture = dir == 0 ? fx : fy;
      r.dissipated_at_rupture = sim.energies().bond;
    } else if (since >= 0) {
      ++since;
      r.max_force_after = std::max(r.max_force_after, std::hypot(f_n, f_t));
      if (since <= 3) r.last_force_after = std::hypot(f_n, f_t);
    }
  }
  r.dissipated_final = sim.energies().bond;
  return r;
}

const meshes::Material kMat;

TEST(SingleBondPlateau, PureTension) {
  const double cap = kMat.cn * kSide;  // 5e4 N
  const RampResult r = run_ramp(BondLaw::kPlateau, 0, 0.98 * cap, 5e7, 0.0);
  ASSERT_GT(r.opening_at_rupture, 0.0) << "the bond never broke";
  EXPECT_NEAR(r.peak_tension / cap, 1.0, 0.01);
  const double delta_c = 2 * kMat.gamma / kMat.cn;  // 10 um
  EXPECT_NEAR(r.opening_at_rupture / delta_c, 1.0, 0.02);
  const double ec = 2 * kMat.gamma * kSide;  // 0.5 J
  EXPECT_NEAR(r.dissipated_at_rupture / ec, 1.0, 0.02);
  EXPECT_NEAR(r.dissipated_final / ec, 1.0, 0.02);
  EXPECT_EQ(r.max_force_after, 0.0);
  std::printf(
      "[ figures  ] tension: peak/(Cn lc) = %.5f, opening/(2g/Cn) = %.5f, E/(2g lc) = "
      "%.5f, max |f| after = %g N\n",
      r.peak_tension / cap, r.opening_at_rupture / delta_c, r.dissipated_final / ec,
      r.max_force_after);
}

TEST(SingleBondPlateau, PureShear) {
  const double cap = kMat.ct * kSide;
  const RampResult r = run_ramp(BondLaw::kPlateau, 1, 0.98 * cap, 5e7, 0.0);
  ASSERT_GT(r.slide_at_rupture, 0.0) << "the bond never broke";
  EXPECT_NEAR(r.peak_shear / cap, 1.0, 0.01);
  EXPECT_LT(r.peak_tension, 1e-6 * cap);  // no normal traction in pure shear
  const double ec = 2 * kMat.gamma * kSide;
  EXPECT_NEAR(r.dissipated_at_rupture / ec, 1.0, 0.02);
  EXPECT_NEAR(r.slide_at_rupture / (2 * kMat.gamma / kMat.ct), 1.0, 0.02);
  std::printf("[ figures  ] shear: peak/(Ct lc) = %.5f, slide/(2g/Ct) = %.5f, E/(2g lc) = %.5f\n",
              r.peak_shear / cap, r.slide_at_rupture / (2 * kMat.gamma / kMat.ct),
              r.dissipated_at_rupture / ec);
}

TEST(SingleBondMohr, BreaksAtCnInTension) {
  const double cap = kMat.cn * kSide;
  const RampResult r = run_ramp(BondLaw::kMohrBrittle, 0, 0.98 * cap, 5e7, 0.0, 20);
  ASSERT_GT(r.applied_at_rupture, 0.0);
  EXPECT_NEAR(r.applied_at_rupture / cap, 1.0, 0.01);
  EXPECT_NEAR(r.peak_tension / cap, 1.0, 0.01);
  EXPECT_EQ(r.max_force_after, 0.0);
  std::printf("[ figures  ] mohr tension: breaks at %.5f Cn lc\n", r.applied_at_rupture / cap);
}

TEST(SingleBondMohr, BreaksAtCtInShearAtZeroNormalForce) {
  const double cap = kMat.ct * kSide;
  const RampResult r = run_ramp(BondLaw::kMohrBrittle, 1, 0.98 * cap, 5e7, 0.0, 20);
  ASSERT_GT(r.applied_at_rupture, 0.0);
  EXPECT_NEAR(r.applied_at_rupture / cap, 1.0, 0.01);
  std::printf("[ figures  ] mohr shear: breaks at %.5f Ct lc\n", r.applied_at_rupture / cap);
}

TEST(SingleBondMohr, ShearStrengthGrowsWithCompressionThenCoulomb) {
  const double n = 2e4;  // N, compressive
  const double strength = kMat.ct * kSide + kMat.ct / kMat.cn * n;
  const RampResult r = run_ramp(BondLaw::kMohrBrittle, 1, 0.98 * strength, 5e7, n, 200);
  ASSERT_GT(r.applied_at_rupture, 0.0);
  EXPECT_NEAR(r.applied_at_rupture / strength, 1.0, 0.01);
  // after rupture the two faces slide with the Coulomb force mu N
  EXPECT_NEAR(r.last_force_after / std::hypot(n, kMat.mu * n), 1.0, 0.01);
  std::printf(
      "[ figures  ] mohr shear under N: breaks at %.5f (Ct lc + Ct/Cn N), then |f| = "
      "%.5f |(N, mu N)|\n",
      r.applied_at_rupture / strength, r.last_force_after / std::hypot(n, kMat.mu * n));
}

}  // namespace
}  // namespace cellbreak::dem
