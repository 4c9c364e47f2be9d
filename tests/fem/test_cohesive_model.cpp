// The model's per-bond outputs on one interface between two square grains (the private
// CohesiveModel, plain C++ header): bond_states and interface_segments agree with
// bond_results, whose force is the one on cell j by cell i with f_n = f.n (compression > 0)
// and f_t = f.t, t = n turned +90 degrees; and the .vtu writer (fragment_id, no date).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "cohesive_model.hpp"

namespace cellbreak::fem {
namespace {

namespace fs = std::filesystem;

constexpr double kSide = 1e-3;

// Grain 0 = [0, L] x [-L, 0] (cell_i), grain 1 = [0, L] x [0, L] (cell_j), n = +y, 2 x 2
// quads each: two face pairs on the one bond.
ModelSetup two_grains() {
  ModelSetup setup;
  const int n = 2;
  for (int grain = 0; grain < 2; ++grain) {
    const int base = static_cast<int>(setup.mesh.vertices.size());
    const double y0 = grain == 0 ? -kSide : 0.0;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        setup.mesh.vertices.push_back({kSide * i / n, y0 + kSide * j / n});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i;
        setup.mesh.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
        setup.mesh.quad_cell.push_back(grain);
      }
  }
  setup.bonds.push_back({0, 1, 0, 0, kSide, {0.0, 1.0}});
  setup.cell_size = kSide;
  setup.parameters.integration = "implicit";  // no step sizes needed
  return setup;
}

// Drives the top edge from `from` to `to` in n committed steps.
void drive(CohesiveModel& model, meshes::Vec2 from, meshes::Vec2 to, int n) {
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    model.set_edge_direction({from.x + f * (to.x - from.x), from.y + f * (to.y - from.y)});
    ASSERT_TRUE(model.solve_displacement(1.0).converged) << "step " << i;
    model.commit();
  }
}

void expect_consistent(const CohesiveModel& model, meshes::BondStateKind expected) {
  const auto results = model.bond_results(1);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].state, expected);
  EXPECT_EQ(model.bond_states(1), std::vector<meshes::BondStateKind>{expected});
  // Mean tractions on side 0 (sigma along n, tau along t): the force on side 1 is their
  // opposite times the length.
  const InterfaceTotals totals = model.interface_totals();
  const double scale = 1e-9 * 10e6 * kSide;
  EXPECT_NEAR(results[0].f_n, -totals.sigma_mean * totals.length, scale);
  EXPECT_NEAR(results[0].f_t, -totals.tau_mean * totals.length, scale);
  EXPECT_NEAR(results[0].force.x, -results[0].f_t, scale);  // t = (-1, 0)
  EXPECT_NEAR(results[0].force.y, results[0].f_n, scale);   // n = (0, 1)
  const auto segments = model.interface_segments();
  ASSERT_EQ(segments.size(), 2u);
  double f_n = 0.0, f_t = 0.0;
  for (const auto& s : segments) {
    EXPECT_EQ(s.bond, 0);
    EXPECT_EQ(s.state, expected);
    const double length = std::hypot(s.p1.x - s.p0.x, s.p1.y - s.p0.y);
    f_n += s.f_n * length;
    f_t += s.f_t * length;
  }
  EXPECT_NEAR(f_n, results[0].f_n, 1e-3 * std::abs(results[0].f_n) + scale);
  EXPECT_NEAR(f_t, results[0].f_t, 1e-3 * std::abs(results[0].f_t) + scale);
}

TEST(CohesiveModel, BondForceStateAndSegmentsShareOneConvention) {
  CohesiveModel model(two_grains());
  model.use_edges(-kSide, kSide, {0.0, 0.0});
  // Elastic shear, top grain moved along +x: the bottom grain holds it back (force on j
  // along -x), so f_t = f.t > 0 with t = (-1, 0).
  drive(model, {0.0, 0.0}, {1e-7, 0.0}, 2);
  expect_consistent(model, meshes::BondStateKind::kIntact);
  EXPECT_GT(model.bond_results(1)[0].f_t, 0.01 * 10e6 * kSide);
  // Compression: f_n > 0.
  drive(model, {1e-7, 0.0}, {0.0, -1e-7}, 2);
  expect_consistent(model, meshes::BondStateKind::kIntact);
  EXPECT_GT(model.bond_results(1)[0].f_n, 0.01 * 10e6 * kSide);
  // Tension past the cap (Cn / K + the grains' stretch ~ 0.4 um), far from rupture (10 um):
  // yielding, f_n = -Cn L.
  drive(model, {0.0, -1e-7}, {0.0, 1e-6}, 20);
  expect_consistent(model, meshes::BondStateKind::kYielding);
  EXPECT_NEAR(model.bond_results(1)[0].f_n, -10e6 * kSide, 1e-2 * 10e6 * kSide);
  // Past Gc: broken, no traction.
  drive(model, {0.0, 1e-6}, {0.0, 1.3e-5}, 480);
  expect_consistent(model, meshes::BondStateKind::kBroken);
  EXPECT_EQ(model.bond_states(2)[1], meshes::BondStateKind::kIntact);  // a bond with no pair
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CohesiveModel, SolutionVtuHasFragmentIdsAndNoDate) {
  const fs::path dir =
      fs::temp_directory_path() / ("cellbreak_fem_test_vtu_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  CohesiveModel model(two_grains());
  model.use_edges(-kSide, kSide, {0.0, 1e-7});
  ASSERT_TRUE(model.solve_displacement(1.0).converged);
  model.commit();
  model.write_solution_vtu(dir / "a.vtu", {5, 7});
  model.write_solution_vtu(dir / "b.vtu", {5, 7});
  model.write_solution_vtu(dir / "plain.vtu", {});
  const std::string a = text_of(dir / "a.vtu");
  EXPECT_EQ(a.find("generated by the deal.II library on"), std::string::npos);
  EXPECT_EQ(text_of(dir / "b.vtu"), a);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "a.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  // deal.II writes cell data as values at the patch points (constant per cell).
  vtkDataArray* grain = grid->GetPointData()->GetArray("grain_id");
  vtkDataArray* fragment = grid->GetPointData()->GetArray("fragment_id");
  ASSERT_NE(grain, nullptr);
  ASSERT_NE(fragment, nullptr);
  ASSERT_GT(grain->GetNumberOfTuples(), 0);
  for (vtkIdType i = 0; i < grain->GetNumberOfTuples(); ++i)
    EXPECT_EQ(fragment->GetTuple1(i), grain->GetTuple1(i) == 0.0 ? 5.0 : 7.0);
  vtkNew<vtkXMLUnstructuredGridReader> plain;
  plain->SetFileName((dir / "plain.vtu").c_str());
  plain->Update();
  EXPECT_NE(plain->GetOutput()->GetPointData()->GetArray("grain_id"), nullptr);
  EXPECT_EQ(plain->GetOutput()->GetPointData()->GetArray("fragment_id"), nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cellbreak::fem
