// Unilateral contact and Coulomb friction: a block on the fixed platen under a normal
// force N and a tangential force T sticks for T < mu N and slides with the closed-form
// acceleration (T - mu N)/m for T > mu N; a column of three blocks under a platen force P
// carries P through every contact, without drift over 1000 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cellbreak/dem/simulation.hpp"
#include "dem_test_samples.hpp"

namespace cellbreak::dem {
namespace {

constexpr double kSide = 5e-3;

struct BlockResult {
  double displacement = 0.0;
  double velocity = 0.0;
  double time = 0.0;
  double mass = 0.0;
};

BlockResult push_block(double normal, double tangential, int steps) {
  meshes::Sample sample = testing::column(kSide, 1);
  sample.loading.platen_friction = 0.4;
  SimulationSettings s;
  s.time_step = 1e-6;
  s.nlgs.tolerance = 1e-12;
  s.nlgs.max_iterations = 500;
  s.top_platen = false;
  Simulation sim(sample, s);
  sim.add_load({.body = 0, .fx0 = tangential, .fy0 = -normal});
  const double x0 = sim.bodies().x[0];
  for (int k = 0; k < steps; ++k) sim.step();
  return {sim.bodies().x[0] - x0, sim.bodies().vx[0], sim.time(), sim.bodies().mass_x[0]};
}

TEST(Coulomb, BlockSticksBelowMuN) {
  const double n = 1e4;
  const BlockResult r = push_block(n, 0.9 * 0.4 * n, 1000);
  EXPECT_LT(std::abs(r.displacement), 1e-12);
  std::printf("[ figures  ] stick: displacement %g m after 1000 steps\n", r.displacement);
}

TEST(Coulomb, BlockSlidesAboveMuNWithTheClosedFormAcceleration) {
  const double n = 1e4, t = 2.0 * 0.4 * n;
  const BlockResult r = push_block(n, t, 200);
  const double a = (t - 0.4 * n) / r.mass;
  EXPECT_NEAR(r.velocity / (a * r.time), 1.0, 0.01);
  EXPECT_NEAR(r.displacement / (0.5 * a * r.time * r.time), 1.0, 0.01);
  std::printf("[ figures  ] slide: v/(a t) = %.6f, x/(a t^2/2) = %.6f\n", r.velocity / (a * r.time),
              r.displacement / (0.5 * a * r.time * r.time));
}

TEST(Column, EveryContactCarriesThePlatenForceWithoutDrift) {
  const meshes::Sample sample = testing::column(kSide, 3);
  SimulationSettings s;
  s.time_step = 1e-6;
  s.nlgs.tolerance = 1e-10;
  s.nlgs.max_iterations = 10000;
  Simulation sim(sample, s);
  const double p = 1e5;
  sim.add_load({.body = sim.bodies().top_platen(), .fy0 = -p});
  const Bodies& b = sim.bodies();
  const std::vector<double> y0(b.y.begin(), b.y.end());
  double worst = 0.0;
  for (int step = 0; step < 1000; ++step) {
    sim.step();
    // normal force through each level: platen-block 0, 0-1, 1-2, 2-platen
    double level[4] = {0, 0, 0, 0};
    int points[4] = {0, 0, 0, 0};
    for (const Interaction& k : sim.interactions()) {
      if (!k.active) continue;
      const int lv = k.a == b.bottom_platen() ? 0 : k.b == b.top_platen() ? 3 : std::max(k.a, k.b);
      level[lv] += k.r_n / s.time_step;
      ++points[lv];
    }
    for (int lv = 0; lv < 4; ++lv) {
      ASSERT_EQ(points[lv], 2) << "edge-edge contact expected at level " << lv;
      worst = std::max(worst, std::abs(level[lv] - p) / p);
    }
  }
  EXPECT_LT(worst, 1e-6);
  std::printf("[ figures  ] column: worst relative contact force error %g over 1000 steps\n",
              worst);
  for (int i = 0; i < b.size(); ++i) EXPECT_LT(std::abs(b.y[i] - y0[i]), 1e-12) << "body " << i;
}

}  // namespace
}  // namespace cellbreak::dem
