// One interface of length L between two square grains in the finite-element model: the
// closed-form figures of the bond law (peak Cn or Ct, dissipation Gc L) must survive the
// discretisation (face pairs, matched Gauss-Lobatto points, sparsity, Newton).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "cellbreak/fem/fem_runs.hpp"

namespace cellbreak::fem {
namespace {

TwoGrainSetup setup() {
  TwoGrainSetup s;  // L = 1 mm, defaults: Cn = Ct = 10 MPa, gamma = 50 J/m^2, E = 50 GPa
  s.divisions = 2;
  // The reference: the return mapping inside Newton. IMPL-EX at one point overshoots the cap
  // by K times the jump increment of the step where yielding starts (checked below).
  s.parameters.integration = "implicit";
  return s;
}

struct Figures {
  double peak = 0.0;
  double work = 0.0;  // work of the imposed displacement up to rupture, J (per 1 m thickness)
  const TwoGrainState* last = nullptr;
};

Figures figures(const std::vector<TwoGrainState>& states, bool shear) {
  Figures f;
  meshes::Vec2 u0{0, 0}, f0{0, 0};
  bool ruptured = false;  // the work is counted up to rupture (friction comes after)
  for (const auto& s : states) {
    if (ruptured) break;
    ruptured = s.broken_points == s.points;
    f.peak = std::max(f.peak, shear ? s.tau : s.sigma);
    f.work += 0.5 * (s.force.x + f0.x) * (s.imposed.x - u0.x) +
              0.5 * (s.force.y + f0.y) * (s.imposed.y - u0.y);
    u0 = s.imposed;
    f0 = s.force;
  }
  f.last = &states.back();
  return f;
}

std::vector<meshes::Vec2> ramp(meshes::Vec2 from, meshes::Vec2 to, int n) {
  std::vector<meshes::Vec2> path;
  for (int i = 1; i <= n; ++i)
    path.push_back({from.x + (to.x - from.x) * i / n, from.y + (to.y - from.y) * i / n});
  return path;
}

TEST(TwoGrains, PureTensionPeakCnDissipationGcL) {
  const TwoGrainSetup s = setup();
  const double delta_c = 2 * s.material.gamma / s.material.cn;  // 10 um
  const auto states = run_two_grain_path(s, ramp({0, 0}, {0, 1.3 * delta_c}, 260));
  const Figures f = figures(states, false);
  ASSERT_TRUE(f.last->converged);
  const double gcl = 2 * s.material.gamma * s.side;
  std::printf("tension: peak/Cn = %.6f, work/(Gc L) = %.6f, dissipated/(Gc L) = %.6f\n",
              f.peak / s.material.cn, f.work / gcl, f.last->dissipated / gcl);
  EXPECT_NEAR(f.peak, s.material.cn, 0.01 * s.material.cn);  // closed form: Cn, +-1 %
  EXPECT_NEAR(f.work, gcl, 0.02 * gcl);                      // Gc L, +-2 %
  EXPECT_NEAR(f.last->dissipated, gcl, 0.02 * gcl);
  EXPECT_EQ(f.last->broken_points, f.last->points);
  EXPECT_LT(std::abs(f.last->sigma), 1e-9 * s.material.cn);  // zero tension after rupture
}

TEST(TwoGrains, PureShearPeakCtDissipationGcL) {
  TwoGrainSetup s = setup();
  s.material.ct = 6e6;
  const double delta_c = 2 * s.material.gamma / s.material.ct;
  const auto states = run_two_grain_path(s, ramp({0, 0}, {1.3 * delta_c, 0}, 260));
  const Figures f = figures(states, true);
  ASSERT_TRUE(f.last->converged);
  const double gcl = 2 * s.material.gamma * s.side;
  std::printf("shear: peak/Ct = %.6f, work/(Gc L) = %.6f, dissipated/(Gc L) = %.6f\n",
              f.peak / s.material.ct, f.work / gcl, f.last->dissipated / gcl);
  EXPECT_NEAR(f.peak, s.material.ct, 0.01 * s.material.ct);
  EXPECT_NEAR(f.work, gcl, 0.02 * gcl);
  EXPECT_NEAR(f.last->dissipated, gcl, 0.02 * gcl);
  EXPECT_EQ(f.last->broken_points, f.last->points);
}

// After rupture: no tension on reopening, the penalty as the only penetration under
// compression, and Coulomb friction mu when the closed crack slides.
TEST(TwoGrains, BrokenInterfaceContactAndFriction) {
  const TwoGrainSetup s = setup();
  const double delta_c = 2 * s.material.gamma / s.material.cn;
  auto path = ramp({0, 0}, {0, 1.3 * delta_c}, 260);
  const auto reopen = ramp({0, 1.3 * delta_c}, {0, -2e-7}, 20);  // close and compress
  path.insert(path.end(), reopen.begin(), reopen.end());
  const auto slide = ramp({0, -2e-7}, {2e-6, -2e-7}, 20);
  path.insert(path.end(), slide.begin(), slide.end());
  const auto states = run_two_grain_path(s, path);
  ASSERT_EQ(states.size(), path.size());
  ASSERT_TRUE(states.back().converged);
  const auto& compressed = states[260 + 19];
  const double k = s.parameters.alpha * s.material.young / s.side;
  ASSERT_LT(compressed.sigma, -1e6);  // the closed crack carries compression
  // penetration = |sigma| / K at every point (uniform here): no penetration beyond it
  EXPECT_NEAR(compressed.max_penetration, -compressed.sigma / k, 0.01 * -compressed.sigma / k);
  const auto& sliding = states.back();
  std::printf("broken: penetration K/|sigma| = %.6f, tau/|sigma| = %.6f (mu = %.2f)\n",
              compressed.max_penetration * k / -compressed.sigma, sliding.tau / -sliding.sigma,
              s.material.mu);
  EXPECT_NEAR(sliding.tau / -sliding.sigma, s.material.mu, 0.01 * s.material.mu);  // mu +-1 %
  // Frictional work of the slide: mu |sigma| L times the frictional slip, i.e. the growth of
  // the mean jump less the stick part mu |sigma| / K (closed form, +-1 %); none before it.
  const double slip = sliding.jump_t - compressed.jump_t - s.material.mu * -sliding.sigma / k;
  const double expected = s.material.mu * -sliding.sigma * s.side * slip;
  std::printf("broken: friction work / (mu |sigma| L slip) = %.6f (slip %.3g m)\n",
              sliding.friction / expected, slip);
  EXPECT_LT(compressed.friction, 1e-6 * expected);
  EXPECT_NEAR(sliding.friction, expected, 0.01 * expected);
  // Reopened (step 261 is still open, 1.3 delta_c -> ...): no tension at all while open.
  EXPECT_LE(states[261].sigma, 1e-9 * s.material.cn);
}

TEST(TwoGrains, ViscousRegularisationIsReportedAndSmall) {
  TwoGrainSetup s = setup();
  s.parameters.viscosity = 1e-4;
  const double delta_c = 2 * s.material.gamma / s.material.cn;
  const auto states = run_two_grain_path(s, ramp({0, 0}, {0, 1.3 * delta_c}, 260));
  const Figures f = figures(states, false);
  const double gcl = 2 * s.material.gamma * s.side;
  ASSERT_TRUE(f.last->converged);
  std::printf("viscous 1e-4: viscous/(Gc L) = %.6f, dissipated/(Gc L) = %.6f\n",
              f.last->viscous / gcl, f.last->dissipated / gcl);
  EXPECT_GT(f.last->viscous, 0.0);
  EXPECT_LT(f.last->viscous, 0.01 * gcl);
  EXPECT_NEAR(f.last->dissipated, gcl, 0.02 * gcl);  // the law's share is still exactly Gc L
  EXPECT_NEAR(f.work, f.last->dissipated + f.last->viscous, 0.02 * gcl);
}

// IMPL-EX at one interface: the committed state is the implicit update, so the law's
// dissipation is exactly Gc L; the traction is extrapolated, so the peak overshoots Cn by
// about one step's elastic traction increment and the extrapolation error (first order in
// the step), shrinking with it.
TEST(TwoGrains, ImplexDissipatesGcLAndConvergesToCnWithTheStep) {
  TwoGrainSetup s = setup();
  s.parameters.integration = "implex";
  const double delta_c = 2 * s.material.gamma / s.material.cn;
  const double gcl = 2 * s.material.gamma * s.side;
  double overshoot[2] = {0.0, 0.0};
  const int steps[2] = {260, 2600};
  for (int i = 0; i < 2; ++i) {
    const auto states = run_two_grain_path(s, ramp({0, 0}, {0, 1.3 * delta_c}, steps[i]));
    const Figures f = figures(states, false);
    ASSERT_TRUE(f.last->converged);
    overshoot[i] = f.peak / s.material.cn - 1.0;
    std::printf("implex %d steps: peak/Cn = %.6f, work/(Gc L) = %.6f, dissipated/(Gc L) = %.6f\n",
                steps[i], f.peak / s.material.cn, f.work / gcl, f.last->dissipated / gcl);
    EXPECT_NEAR(f.last->dissipated, gcl, 1e-9 * gcl);  // the stored state: exactly Gc L
    EXPECT_EQ(f.last->broken_points, f.last->points);
    if (i == 1) {
      EXPECT_NEAR(f.work, gcl, 0.02 * gcl);  // work of the load: Gc L, +-2 %
    }
  }
  // Measured 1.16 Cn at 260 steps and 0.116 Cn at 2600: first order in the step. At one
  // isolated point the step must be small; in a disk the redistribution is gradual.
  EXPECT_GT(overshoot[1], 0.0);
  EXPECT_LT(overshoot[1], 0.2 * overshoot[0]);
}

}  // namespace
}  // namespace cellbreak::fem
