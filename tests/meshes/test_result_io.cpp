// result.json: deterministic round trip and a validating reader.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/result_io.hpp"

namespace cellbreak::meshes {
namespace {

Result example_result() {
  const Sample sample = testing::two_by_two_sample();
  Result r;
  r.method = "dem";
  r.law = "plateau";
  r.stop_reason = StopReason::kFailed;
  r.solver_settings = {{"tolerance", 1e-5}, {"theta", 0.5}};
  r.solver_statistics = {{"steps", 1234}, {"unconverged_steps", 0}};
  r.sample = summarise_sample(sample, "sample.json");
  r.peak.found = true;
  r.peak.criterion = meshes::FailureCriterion::kSplit;
  r.peak.force = 7.85e5;
  r.peak.step = 1000;
  fill_peak_stresses(r.peak, sample.diameter, sample.material.cn);
  r.energies.platen_work = 12.5;
  r.energies.bond_dissipation = 0.1 / 3.0;
  for (const Bond& b : sample.bonds) {
    BondResult br;
    br.cell_i = b.cell_i;
    br.cell_j = b.cell_j;
    br.state = b.cell_i == 0 ? BondStateKind::kBroken : BondStateKind::kIntact;
    br.force = {1.0 / 7.0, -2.0};
    br.branch = r.sample.cell_centroids[b.cell_j] - r.sample.cell_centroids[b.cell_i];
    br.length = b.length;
    r.bonds.push_back(br);
  }
  r.platen_contacts = {{Platen::kBottom, 0, 0, {-0.0125, -0.0125}, {0.1, 7.0e5}},
                       {Platen::kTop, 8, 3, {0.0125, 0.0125}, {-0.1, -7.0e5}}};
  r.curve_csv = "curve.csv";
  r.pvd = "vtk/dem.pvd";
  return r;
}

TEST(ResultIo, PeakStressesFollowTheirDefinitions) {
  const Result r = example_result();
  EXPECT_DOUBLE_EQ(r.peak.sigma_yy, 7.85e5 / 0.05);
  EXPECT_DOUBLE_EQ(r.peak.sigma_c, 2.0 * 7.85e5 / (std::numbers::pi * 0.05));
  EXPECT_DOUBLE_EQ(r.peak.sigma_c_over_cn, r.peak.sigma_c / 10e6);
  EXPECT_NEAR(r.sample.area, 4 * std::pow(0.025 / std::sqrt(2.0), 2), 1e-18);
}

TEST(ResultIo, RoundTripIsByteIdentical) {
  const std::string text = result_to_json_text(example_result());
  const Result back = result_from_json_text(text, "r.json");
  EXPECT_EQ(result_to_json_text(back), text);
  EXPECT_EQ(back.bonds[0].state, BondStateKind::kBroken);
  EXPECT_EQ(back.bonds[0].force.x, 1.0 / 7.0);
  EXPECT_EQ(back.solver_statistics.at("steps").get<int>(), 1234);
  ASSERT_EQ(back.platen_contacts.size(), 2u);
  EXPECT_EQ(back.platen_contacts[1].platen, Platen::kTop);
  EXPECT_EQ(back.platen_contacts[1].vertex, 8);
  EXPECT_EQ(back.platen_contacts[1].cell, 3);
  EXPECT_EQ(back.platen_contacts[0].force.y, 7.0e5);
}

TEST(ResultIo, VersionTwoIsReadWithoutPlatenContacts) {
  std::string text = result_to_json_text(example_result());
  text.replace(text.find("\"version\": 3"), 12, "\"version\": 2");
  const auto at = text.find("\"platen_contacts\"");
  ASSERT_NE(at, std::string::npos);
  const Result back = result_from_json_text(text, "r.json");  // the field is ignored
  EXPECT_TRUE(back.platen_contacts.empty());
  text.replace(text.find("\"version\": 2"), 12, "\"version\": 4");
  EXPECT_THROW(result_from_json_text(text, "r.json"), InputError);
}

TEST(ResultIo, RejectsBadFields) {
  const std::string text = result_to_json_text(example_result());
  auto error_of = [](const std::string& t) {
    try {
      result_from_json_text(t, "r.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_NE(error_of(replaced("\"method\": \"dem\"", "\"method\": \"abc\"")).find("r.json: method"),
            std::string::npos);
  EXPECT_NE(
      error_of(replaced("\"state\": \"broken\"", "\"state\": \"melted\"")).find("bonds[0].state"),
      std::string::npos);
  EXPECT_NE(error_of(replaced("\"found\"", "\"lost\"")).find("peak.found: missing field"),
            std::string::npos);
  EXPECT_NE(error_of(text.substr(0, 100)).find("malformed JSON"), std::string::npos);
  EXPECT_NE(error_of(replaced("\"platen\": \"top\"", "\"platen\": \"side\""))
                .find("platen_contacts[1].platen"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"cell\": 3", "\"cell\": 4")).find("platen_contacts[1].cell"),
            std::string::npos);
}

}  // namespace
}  // namespace cellbreak::meshes
