// Crack patterns coloured by fragment, and the three states read back from a run's
// interfaces series: the two-cell split of the fragment tests and a diametral split of a
// generated disk.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/compare/crack_pattern_svg.hpp"
#include "cellbreak/compare/crack_states.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/vtk_input.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::compare {
namespace {

namespace fs = std::filesystem;
using meshes::BondStateKind;

TEST(CrackPattern, TheTwoCellSplitHasExactlyTwoFragmentColours) {
  const meshes::Sample s = testing::strip_sample({0.01, 0.01}, 0.01);
  const std::string split = crack_pattern_svg(s, {BondStateKind::kBroken});
  EXPECT_EQ(fragment_colours_of_svg(split).size(), 2u);
  EXPECT_NE(split.find("stroke=\"#c0392b\""), std::string::npos);  // the broken bond
  // Yielding holds the cells together: one fragment, the bond drawn lighter.
  const std::string yielding = crack_pattern_svg(s, {BondStateKind::kYielding});
  EXPECT_EQ(fragment_colours_of_svg(yielding).size(), 1u);
  EXPECT_NE(yielding.find("stroke=\"#f39c12\""), std::string::npos);
}

meshes::Sample small_disk() {
  meshes::GeneratorParameters p;
  p.n_reference = 100;
  p.lloyd_iterations = 10;
  return meshes::generate_sample(p);
}

// Interfaces with every bond whose cells lie on both sides of x = 0 in `state`.
std::vector<meshes::InterfaceSegment> diametral(const meshes::Sample& s, BondStateKind state) {
  std::vector<meshes::InterfaceSegment> segments;
  const auto centroid_x = [&](int c) {
    double x = 0;
    for (int v : s.cells[static_cast<std::size_t>(c)]) x += s.vertices[v].x;
    return x / static_cast<double>(s.cells[static_cast<std::size_t>(c)].size());
  };
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const auto& bond = s.bonds[b];
    const bool across = (centroid_x(bond.cell_i) < 0) != (centroid_x(bond.cell_j) < 0);
    segments.push_back({s.vertices[bond.v0], s.vertices[bond.v1], static_cast<int>(b),
                        across ? state : BondStateKind::kIntact, 0, 0, 0});
  }
  return segments;
}

TEST(CrackPattern, TheFailureStateOfASplitRunIsReadFromTheSeriesAndShowsTwoFragments) {
  const meshes::Sample s = small_disk();
  const fs::path root =
      fs::temp_directory_path() / ("cellbreak_crack_test_" + std::to_string(getpid()));
  fs::create_directories(root / "run" / "vtk");
  // Frames at t = 1e-5 (yielding), 3e-5 (the failure step 2: split) and 5e-5 (end).
  meshes::write_interfaces_vtp(diametral(s, BondStateKind::kYielding),
                               root / "run/vtk/interfaces_0000.vtp");
  meshes::write_interfaces_vtp(diametral(s, BondStateKind::kBroken),
                               root / "run/vtk/interfaces_0001.vtp");
  meshes::write_interfaces_vtp(diametral(s, BondStateKind::kBroken),
                               root / "run/vtk/interfaces_0002.vtp");
  meshes::write_pvd({{1e-5, "cells_0000.vtp", 0},
                     {1e-5, "interfaces_0000.vtp", 2},
                     {3e-5, "interfaces_0001.vtp", 2},
                     {5e-5, "interfaces_0002.vtp", 2}},
                    root / "run/vtk/dem.pvd");
  std::ofstream(root / "run/curve.csv") << "step,time\n0,1e-05\n1,2e-05\n2,3e-05\n3,4e-05\n";
  LoadedRun run;
  run.job.method = "dem";
  run.ok = true;
  run.failure_step = 2;
  run.pvd = "run/vtk/dem.pvd";
  run.curve_csv = "run/curve.csv";
  run.bond_states.assign(s.bonds.size(), BondStateKind::kIntact);
  const auto states = crack_states(run, root, static_cast<int>(s.bonds.size()));
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].name, "Fc");
  ASSERT_TRUE(states[1].ok) << states[1].why;
  EXPECT_EQ(states[1].where, "run/vtk/interfaces_0001.vtp");
  EXPECT_NEAR(states[1].time, 3e-5, 1e-18);
  ASSERT_TRUE(states[2].ok) << states[2].why;
  EXPECT_EQ(states[2].where, "run/vtk/interfaces_0002.vtp");
  EXPECT_EQ(fragment_colours_of_svg(crack_pattern_svg(s, states[0].bonds)).size(), 1u);
  const std::string failure = crack_pattern_svg(s, states[1].bonds);
  EXPECT_GE(fragment_colours_of_svg(failure).size(), 2u);
  EXPECT_LT(failure.size(), 40000u) << "thumbnail too large";
  // With the run's limit load computed, its mechanism is a fourth state (moving points: 1).
  fs::create_directories(root / "run/limit/vtk");
  meshes::write_interfaces_vtp(diametral(s, BondStateKind::kYielding),
                               root / "run/limit/vtk/interfaces_0000.vtp");
  const auto with_limit = crack_states(run, root, static_cast<int>(s.bonds.size()));
  ASSERT_EQ(with_limit.size(), 4u);
  ASSERT_TRUE(with_limit[3].ok) << with_limit[3].why;
  EXPECT_EQ(with_limit[3].name, "limit mechanism");
  // The diametral bonds move (drawn yielding), the others stay: the failure state's pattern.
  std::vector<BondStateKind> moving = states[1].bonds;
  for (auto& state : moving) {
    if (state == BondStateKind::kBroken) state = BondStateKind::kYielding;
  }
  EXPECT_EQ(with_limit[3].bonds, moving);
  fs::remove_all(root);
}

TEST(CrackPattern, ABondIsBrokenOnlyWhenEveryPieceIs) {
  const fs::path path =
      fs::temp_directory_path() / ("cellbreak_pieces_" + std::to_string(getpid()) + ".vtp");
  meshes::write_interfaces_vtp({{{0, 0}, {1, 0}, 0, BondStateKind::kBroken, 1, 0, 0},
                                {{1, 0}, {2, 0}, 0, BondStateKind::kYielding, 0.5, 0, 0},
                                {{0, 1}, {1, 1}, 1, BondStateKind::kBroken, 1, 0, 0}},
                               path);
  EXPECT_EQ(meshes::read_interface_states(path, 3),
            (std::vector<BondStateKind>{BondStateKind::kYielding, BondStateKind::kBroken,
                                        BondStateKind::kIntact}));
  fs::remove(path);
}

}  // namespace
}  // namespace cellbreak::compare
