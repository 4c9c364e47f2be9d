// The sample reader rejects every broken invariant with one line naming file and field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cellbreak/meshes/sample_validation.hpp"

namespace cellbreak::meshes {
namespace {

// Runs validation and returns the error message ("" when valid).
std::string validation_error(const Sample& s) {
  try {
    validate_sample(s, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_rejected(const Sample& s, const std::string& field) {
  const std::string message = validation_error(s);
  EXPECT_NE(message.find("s.json: "), std::string::npos) << message;
  EXPECT_NE(message.find(field), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST(SampleValidation, HandMadeSampleIsValid) {
  EXPECT_EQ(validation_error(testing::two_by_two_sample()), "");
}

TEST(SampleValidation, RejectsNegativeAndNanDiameter) {
  Sample s = testing::two_by_two_sample();
  s.diameter = -0.05;
  expect_rejected(s, "geometry.diameter");
  s.diameter = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, "geometry.diameter");
}

TEST(SampleValidation, RejectsNegativeOrNanStrength) {
  Sample s = testing::two_by_two_sample();
  s.material.cn = -1.0;
  expect_rejected(s, "material.cn");
  s = testing::two_by_two_sample();
  s.material.ct = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, "material.ct");
  s = testing::two_by_two_sample();
  s.material.law = "glue";
  expect_rejected(s, "material.law");
}

TEST(SampleValidation, RejectsEtaOutOfRange) {
  Sample s = testing::two_by_two_sample();
  s.generation.eta_target = 0.5;
  expect_rejected(s, "generation.eta_target");
  s.generation.eta_target = 11.0;
  expect_rejected(s, "generation.eta_target");
}

TEST(SampleValidation, RejectsNonConvexCell) {
  Sample s = testing::two_by_two_sample();
  // Push the shared centre vertex inside cell 0 -> cell 0 becomes a dart (non-convex).
  const double a = s.vertices[8].x;
  s.vertices[4] = {-0.6 * a, -0.6 * a};
  expect_rejected(s, "geometry.cells[");
}

TEST(SampleValidation, RejectsClockwiseCell) {
  Sample s = testing::two_by_two_sample();
  std::reverse(s.cells[0].begin(), s.cells[0].end());
  expect_rejected(s, "geometry.cells[0]");
}

TEST(SampleValidation, RejectsCellsThatDoNotTile) {
  Sample s = testing::two_by_two_sample();
  s.cells.pop_back();  // a hole where cell 3 was
  s.bonds.pop_back();
  s.bonds.pop_back();
  expect_rejected(s, "geometry.");
  Sample overlap = testing::two_by_two_sample();
  overlap.cells.push_back(overlap.cells[0]);  // the same cell twice
  expect_rejected(overlap, "geometry.cells");
}

TEST(SampleValidation, RejectsBondNamingMissingCell) {
  Sample s = testing::two_by_two_sample();
  s.bonds[1].cell_j = 99;
  expect_rejected(s, "geometry.bonds[1].cells");
}

TEST(SampleValidation, RejectsMissingOrExtraBond) {
  Sample s = testing::two_by_two_sample();
  s.bonds.pop_back();
  expect_rejected(s, "has no bond");
  s = testing::two_by_two_sample();
  s.bonds.push_back(s.bonds[0]);
  expect_rejected(s, "duplicate bond");
}

TEST(SampleValidation, RejectsBoundaryEdgeAsBond) {
  Sample s = testing::two_by_two_sample();
  s.bonds[0].v0 = 0;  // edge 0-1 lies on the boundary
  s.bonds[0].v1 = 1;
  expect_rejected(s, "geometry.bonds[0]");
}

TEST(SampleValidation, RejectsWrongBondNormal) {
  Sample s = testing::two_by_two_sample();
  s.bonds[0].normal = {-1.0, 0.0};
  expect_rejected(s, "geometry.bonds[0].normal");
}

}  // namespace
}  // namespace cellbreak::meshes
