// The bond law at one interface point against its closed form (docs/design.md, "The bond law"):
// caps, plateau, dissipation exactly Gc whatever the mode mix, contact and friction after
// rupture, and the consistent tangent against finite differences.
#include <cmath>

#include <gtest/gtest.h>

#include "cellbreak/fem/interface_law.hpp"

namespace cellbreak::fem {
namespace {

InterfaceLaw default_law() {
  InterfaceLaw law;  // Cn = Ct = 10 MPa, Gc = 100 J/m^2 (delta_c = 10 um), K = 1e15 Pa/m
  return law;
}

struct PathTotals {
  double peak = 0.0;
  double work = 0.0;  // integral of traction . d jump (trapezoid)
  double w_at_end = 0.0;
  bool broken = false;
  double last_traction = 0.0;
};

// Monotonic opening (mode 0) or slip (mode 1) from 0 to `end` in n steps.
PathTotals drive(const InterfaceLaw& law, int mode, double end, int n) {
  PathTotals totals;
  InterfacePointState state;
  double previous = 0.0;
  double previous_jump = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double jump = end * i / n;
    const auto r =
        evaluate_interface_point(law, state, mode == 0 ? jump : 0.0, mode == 1 ? jump : 0.0);
    const double traction = mode == 0 ? r.sigma : r.tau;
    totals.peak = std::max(totals.peak, traction);
    totals.work += 0.5 * (traction + previous) * (jump - previous_jump);
    previous = traction;
    previous_jump = jump;
    state = r.state;
    totals.last_traction = traction;
  }
  totals.w_at_end = state.w;
  totals.broken = state.broken;
  return totals;
}

TEST(InterfaceLaw, PureTensionPeaksAtCnAndDissipatesGc) {
  const InterfaceLaw law = default_law();
  const double delta_c = law.gc / law.cn;
  const PathTotals t = drive(law, 0, 1.2 * delta_c, 2400);
  EXPECT_NEAR(t.peak, law.cn, 1e-9 * law.cn);  // closed form: cap Cn
  EXPECT_TRUE(t.broken);
  EXPECT_DOUBLE_EQ(t.w_at_end, law.gc);         // state: exactly Gc
  EXPECT_NEAR(t.work, law.gc, 0.002 * law.gc);  // work of the traction: Gc
  EXPECT_EQ(t.last_traction, 0.0);              // no tension after rupture
}

TEST(InterfaceLaw, PureShearPeaksAtCtAndDissipatesGc) {
  InterfaceLaw law = default_law();
  law.ct = 5e6;  // distinct from Cn so that the cap used is visible
  const PathTotals t = drive(law, 1, 1.2 * law.gc / law.ct, 2400);
  EXPECT_NEAR(t.peak, law.ct, 1e-9 * law.ct);
  EXPECT_TRUE(t.broken);
  EXPECT_DOUBLE_EQ(t.w_at_end, law.gc);
  EXPECT_NEAR(t.work, law.gc, 0.002 * law.gc);
}

TEST(InterfaceLaw, WithoutDropTheRuptureComesAtGc) {
  InterfaceLaw law = default_law();
  law.drop_fraction = 0.0;  // the drop falls back to its stability minimum 2 (Cn^2 + Ct^2) / K
  const PathTotals t = drive(law, 0, 1.2 * law.gc / law.cn, 12000);
  EXPECT_TRUE(t.broken);
  EXPECT_NEAR(t.work, law.gc, 0.002 * law.gc);
}

TEST(InterfaceLaw, MixedModeBreaksWithExactlyGc) {
  const InterfaceLaw law = default_law();
  InterfacePointState state;
  double work = 0.0;
  double sigma0 = 0.0, tau0 = 0.0, n0 = 0.0, t0 = 0.0;
  for (int i = 1; i <= 4000 && !state.broken; ++i) {
    const double n = 1e-5 * i / 4000.0, t = 0.7e-5 * i / 4000.0;
    const auto r = evaluate_interface_point(law, state, n, t);
    work += 0.5 * (r.sigma + sigma0) * (n - n0) + 0.5 * (r.tau + tau0) * (t - t0);
    sigma0 = r.sigma, tau0 = r.tau, n0 = n, t0 = t;
    EXPECT_LE(r.sigma, law.cn * (1 + 1e-12));
    EXPECT_LE(std::abs(r.tau), law.ct * (1 + 1e-12));
    state = r.state;
  }
  ASSERT_TRUE(state.broken);
  EXPECT_DOUBLE_EQ(state.w, law.gc);
  EXPECT_NEAR(work, law.gc, 0.005 * law.gc);
}

TEST(InterfaceLaw, CompressionIsUnlimitedWhileIntact) {
  const InterfaceLaw law = default_law();
  const auto r = evaluate_interface_point(law, {}, -1e-6, 0.0);
  EXPECT_DOUBLE_EQ(r.sigma, -law.stiffness * 1e-6);  // -1e9 Pa, far beyond Cn: no cap
  EXPECT_EQ(r.mode, InterfaceMode::kElastic);
  EXPECT_DOUBLE_EQ(r.state.w, 0.0);
}

TEST(InterfaceLaw, BrokenContactHasNoTensionAndCoulombFriction) {
  const InterfaceLaw law = default_law();
  InterfacePointState broken;
  broken.broken = true;
  broken.w = law.gc;
  const auto open = evaluate_interface_point(law, broken, 1e-6, 3e-6);
  EXPECT_EQ(open.sigma, 0.0);
  EXPECT_EQ(open.tau, 0.0);
  const auto closed = evaluate_interface_point(law, open.state, -1e-8, 3e-6 + 1e-5);
  EXPECT_DOUBLE_EQ(closed.sigma, -law.stiffness * 1e-8);       // penalty penetration
  EXPECT_NEAR(closed.tau, law.mu * 1e7, 1e-9 * law.mu * 1e7);  // sliding: |tau| = mu |sigma|
  const auto stuck = evaluate_interface_point(law, open.state, -1e-8, 3e-6 + 1e-9);
  EXPECT_NEAR(stuck.tau, law.stiffness * 1e-9, 1e-6 * law.stiffness * 1e-9);  // stick
}

// Frictional work after rupture: a closed crack (penetration 1e-8 m, |sigma| = 1e7 Pa) slid
// by 2e-6 m in 20 steps dissipates mu |sigma| (2e-6 - mu |sigma| / K) per unit length: the
// stick part mu |sigma| / K is stored, not dissipated; an open crack dissipates nothing.
TEST(InterfaceLaw, SlidingBrokenPointDissipatesMuSigmaTimesSlip) {
  const InterfaceLaw law = default_law();
  InterfacePointState state;
  state.broken = true;
  state.w = law.gc;
  state = evaluate_interface_point(law, state, -1e-8, 0.0).state;  // close the crack
  for (int i = 1; i <= 20; ++i) state = evaluate_interface_point(law, state, -1e-8, 1e-7 * i).state;
  const double pressure = law.stiffness * 1e-8;
  const double expected = law.mu * pressure * (2e-6 - law.mu * pressure / law.stiffness);
  EXPECT_NEAR(state.friction, expected, 1e-9 * expected);
  const double before = state.friction;
  state = evaluate_interface_point(law, state, 1e-6, 5e-6).state;  // open and move
  EXPECT_EQ(state.friction, before);
}

// The consistent tangent matches central differences in every regime.
TEST(InterfaceLaw, TangentMatchesFiniteDifferences) {
  InterfaceLaw law = default_law();
  InterfacePointState plateau;
  plateau.plastic_n = 2e-6;
  plateau.w = 20.0;
  InterfacePointState drop;
  drop.plastic_n = 9.5e-6;
  drop.plastic_t = 1e-7;
  drop.w = 98.5;
  InterfacePointState broken;
  broken.broken = true;
  broken.w = law.gc;
  struct Case {
    InterfacePointState state;
    double n, t;
  };
  const Case cases[] = {{{}, 2e-9, -3e-9},       {plateau, 2.1e-6, 1e-9}, {drop, 9.52e-6, 1.005e-7},
                        {drop, 9.52e-6, 1.3e-7}, {broken, -1e-8, 1e-10},  {broken, -1e-8, 5e-8}};
  for (const auto& c : cases) {
    const auto r = evaluate_interface_point(law, c.state, c.n, c.t);
    const double h = 1e-13;
    for (int j = 0; j < 2; ++j) {
      const auto plus =
          evaluate_interface_point(law, c.state, c.n + (j == 0 ? h : 0), c.t + (j == 1 ? h : 0));
      const auto minus =
          evaluate_interface_point(law, c.state, c.n - (j == 0 ? h : 0), c.t - (j == 1 ? h : 0));
      const double fd_sigma = (plus.sigma - minus.sigma) / (2 * h);
      const double fd_tau = (plus.tau - minus.tau) / (2 * h);
      const double scale = law.stiffness * 1e-4 + std::abs(r.tangent[0][j]) * 1e-4;
      EXPECT_NEAR(r.tangent[0][j], fd_sigma, scale) << "n=" << c.n << " t=" << c.t << " j=" << j;
      EXPECT_NEAR(r.tangent[1][j], fd_tau, scale) << "n=" << c.n << " t=" << c.t << " j=" << j;
    }
  }
}

TEST(InterfaceLaw, ViscousTermIsReportedAndVanishesAtRest) {
  InterfaceLaw law = default_law();
  law.viscosity = 0.1;
  InterfacePointState state;
  const auto r = evaluate_interface_point(law, state, 1e-9, 0.0);
  EXPECT_NEAR(r.sigma, 1.1 * law.stiffness * 1e-9, 1e-6);
  EXPECT_NEAR(r.viscous_work, 0.1 * law.stiffness * 1e-18, 1e-12);
  const auto again = evaluate_interface_point(law, r.state, 1e-9, 0.0);
  EXPECT_NEAR(again.sigma, law.stiffness * 1e-9, 1e-6);
  EXPECT_EQ(again.viscous_work, 0.0);
}

// IMPL-EX: within a step the traction is K (jump - extrapolated plastic opening), linear
// with the constant tangent K; the state returned is the implicit return mapping's; broken
// points keep the contact law.
TEST(InterfaceLaw, ImplexExtrapolatesTheTractionAndCommitsTheImplicitState) {
  const InterfaceLaw law = default_law();
  const double k = law.stiffness;
  // Two converged steps on the plateau in tension: plastic opening 1 um then 2 um.
  const double dy = law.cn / k;
  InterfacePointState previous = evaluate_interface_point(law, {}, 1e-6 + dy, 0.0).state;
  InterfacePointState committed = evaluate_interface_point(law, previous, 2e-6 + dy, 0.0).state;
  ASSERT_NEAR(committed.plastic_n - previous.plastic_n, 1e-6, 1e-12);
  const double jump = 2.6e-6 + dy;
  const double ratio = 0.5;  // half the last step: extrapolated opening 2.5 um
  const auto r = evaluate_interface_point_implex(law, committed, previous, ratio, jump, 4e-9);
  EXPECT_NEAR(r.sigma, k * (jump - 2.5e-6), 1e-6 * law.cn);  // Cn + 0.1 um K: over the cap
  EXPECT_NEAR(r.tau, k * 4e-9, 1e-6 * law.cn);               // no slip yet: elastic
  EXPECT_EQ(r.tangent[0][0], k);
  EXPECT_EQ(r.tangent[1][1], k);
  EXPECT_EQ(r.tangent[0][1], 0.0);
  EXPECT_EQ(r.tangent[1][0], 0.0);
  const auto implicit = evaluate_interface_point(law, committed, jump, 4e-9);
  EXPECT_NEAR(implicit.sigma, law.cn, 1e-9 * law.cn);  // the implicit traction is capped
  EXPECT_EQ(r.state.plastic_n, implicit.state.plastic_n);
  EXPECT_EQ(r.state.w, implicit.state.w);
  EXPECT_EQ(r.mode, implicit.mode);
  // Broken: identical to the implicit contact response.
  InterfacePointState broken;
  broken.broken = true;
  broken.w = law.gc;
  const auto c = evaluate_interface_point_implex(law, broken, broken, 1.0, -1e-8, 2e-9);
  const auto ci = evaluate_interface_point(law, broken, -1e-8, 2e-9);
  EXPECT_EQ(c.sigma, ci.sigma);
  EXPECT_EQ(c.tau, ci.tau);
}

// IMPL-EX friction at a broken point: linear in the jump with the stick tangent K about the
// friction slip of the last step, extrapolated while sliding; no friction if it was open;
// ratio 0 (probe, restored state) is the implicit law; the state is always the implicit one.
TEST(InterfaceLaw, ImplexFrictionIsLinearAboutTheExtrapolatedSlip) {
  const InterfaceLaw law = default_law();
  const double k = law.stiffness;
  InterfacePointState broken;
  broken.broken = true;
  broken.w = law.gc;
  // Two converged steps sliding along +t under the same compression: slip 1 um then 2 um.
  const double dn = -1e-8;  // |sigma| = 1e-8 K, cap mu 1e-8 K
  const double cap = law.mu * 1e-8;
  const auto previous = evaluate_interface_point(law, broken, dn, 1e-6 + cap).state;
  ASSERT_EQ(previous.contact, ContactRegime::kSliding);
  const auto committed = evaluate_interface_point(law, previous, dn, 2e-6 + cap).state;
  ASSERT_EQ(committed.contact, ContactRegime::kSliding);
  ASSERT_NEAR(committed.plastic_t - previous.plastic_t, 1e-6, 1e-15);
  // Half a step: extrapolated slip 2.5 um; the jump went back, so the implicit law sticks.
  const double jt = 2e-6 + 0.5 * cap;
  const auto r = evaluate_interface_point_implex(law, committed, previous, 0.5, dn, jt);
  EXPECT_NEAR(r.sigma, k * dn, 1e-9 * law.cn);
  EXPECT_NEAR(r.tau, k * (jt - committed.plastic_t - 0.5e-6), 1e-6 * law.cn);
  EXPECT_EQ(r.tangent[0][0], k);
  EXPECT_EQ(r.tangent[1][1], k);
  EXPECT_EQ(r.tangent[1][0], 0.0);
  const auto implicit = evaluate_interface_point(law, committed, dn, jt);
  EXPECT_EQ(r.state.plastic_t, implicit.state.plastic_t);
  EXPECT_EQ(r.state.contact, implicit.state.contact);
  EXPECT_EQ(implicit.state.contact, ContactRegime::kStick);
  // Open at the last step: no friction inside this one, even if it closes.
  const auto open = evaluate_interface_point(law, committed, 1e-9, jt).state;
  ASSERT_EQ(open.contact, ContactRegime::kOpen);
  const auto closing = evaluate_interface_point_implex(law, open, committed, 1.0, dn, jt + 1e-7);
  EXPECT_EQ(closing.tau, 0.0);
  EXPECT_NEAR(closing.sigma, k * dn, 1e-9 * law.cn);
  // ratio 0: the implicit contact law.
  const auto zero = evaluate_interface_point_implex(law, committed, previous, 0.0, dn, jt);
  EXPECT_EQ(zero.tau, implicit.tau);
  EXPECT_EQ(zero.tangent, implicit.tangent);
}

}  // namespace
}  // namespace cellbreak::fem
