// The intact disk between the platens against the closed-form Brazilian-disk field
// (docs/design.md; Timoshenko & Goodier, Frocht): centre sigma_xx = 2P/(pi d), sigma_yy =
// -6P/(pi d) within 3 %, sigma_yy(y) and sigma_xx along the loaded diameter for |y| < 0.5R
// within 5 %; and the same disk as one grain, which measures the stiffness lost to the
// interface penalty (docs/design.md: about 2 % at alpha = 50). eta = 1, N0 = 100, refine 1, p = 2.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "../meshes/generated_samples.hpp"
#include "cellbreak/fem/fem_runs.hpp"

namespace cellbreak::fem {
namespace {

constexpr double kPi = std::numbers::pi;

FemParameters disk_parameters() {
  FemParameters p;
  p.refine = 1;
  p.degree = 2;
  return p;
}

// sigma_yy on the loaded diameter, tension positive (docs/design.md).
double sigma_yy_closed_form(double p, double d, double y) {
  return -(2 * p / kPi) * (2 / (d - 2 * y) + 2 / (d + 2 * y) - 1 / d);
}

std::vector<meshes::Vec2> diameter_points(double radius) {
  std::vector<meshes::Vec2> points;
  for (int i = -5; i <= 5; ++i) points.push_back({0.0, 0.1 * i * radius * 0.999});
  return points;
}

TEST(ElasticDisk, MatchesTheClosedFormWithInterfaces) {
  const auto& sample = testing::generated_sample(100, 1.0);
  const double d = sample.diameter;
  const auto points = diameter_points(0.5 * d);
  const auto field = solve_elastic_disk(sample, disk_parameters(), false, 2e-6, points);
  const double p = field.force;
  ASSERT_GT(p, 0.0);
  EXPECT_NEAR(field.bottom_force, p, 1e-6 * p);  // equilibrium of the platens
  const auto& centre = field.stress[5];
  std::printf(
      "disk with interfaces: %d dofs, P = %.6g N, centre sxx/(2P/pi d) = %.4f, "
      "syy/(-6P/pi d) = %.4f\n",
      field.n_dofs, p, centre[0] / (2 * p / (kPi * d)), centre[1] / (-6 * p / (kPi * d)));
  EXPECT_NEAR(centre[0], 2 * p / (kPi * d), 0.03 * 2 * p / (kPi * d));
  EXPECT_NEAR(centre[1], -6 * p / (kPi * d), 0.03 * 6 * p / (kPi * d));
  double worst_yy = 0.0, worst_xx = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double expected_yy = sigma_yy_closed_form(p, d, points[i].y);
    const double expected_xx = 2 * p / (kPi * d);
    worst_yy = std::max(worst_yy, std::abs(field.stress[i][1] / expected_yy - 1));
    worst_xx = std::max(worst_xx, std::abs(field.stress[i][0] / expected_xx - 1));
    EXPECT_NEAR(field.stress[i][1], expected_yy, 0.05 * std::abs(expected_yy)) << points[i].y;
    EXPECT_NEAR(field.stress[i][0], expected_xx, 0.05 * expected_xx) << points[i].y;
  }
  std::printf("loaded diameter |y| <= 0.5R: worst relative error syy %.4f, sxx %.4f\n", worst_yy,
              worst_xx);
}

TEST(ElasticDisk, OneGrainGivesTheSameFieldAndTheStiffnessLossIsSmall) {
  const auto& sample = testing::generated_sample(100, 1.0);
  const double d = sample.diameter;
  const std::vector<meshes::Vec2> centre{{0.0, 0.0}};
  const auto bonded = solve_elastic_disk(sample, disk_parameters(), false, 2e-6, centre);
  const auto solid = solve_elastic_disk(sample, disk_parameters(), true, 2e-6, centre);
  const double p = solid.force;
  EXPECT_NEAR(solid.stress[0][0], 2 * p / (kPi * d), 0.03 * 2 * p / (kPi * d));
  EXPECT_NEAR(solid.stress[0][1], -6 * p / (kPi * d), 0.03 * 6 * p / (kPi * d));
  const double loss = 1.0 - bonded.force / solid.force;
  std::printf(
      "one grain: %d dofs, P = %.6g N; with interfaces P = %.6g N: stiffness loss %.4f "
      "at alpha = %.0f (K = %.4g Pa/m)\n",
      solid.n_dofs, solid.force, bonded.force, loss, disk_parameters().alpha,
      bonded.interface_stiffness);
  EXPECT_GT(loss, 0.0);   // the penalty can only add compliance
  EXPECT_LT(loss, 0.03);  // docs/design.md: < 3 % at the default alpha
}

}  // namespace
}  // namespace cellbreak::fem
