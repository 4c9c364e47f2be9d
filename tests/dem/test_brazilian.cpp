// The Brazilian test on an eta = 1, N0 = 100 sample (meshes' generator): strength range,
// crack location, energy balance through failure, convergence in time step and load
// increment, determinism, and the ParaView files read back with VTK's XML readers.
// To keep the suite fast the runs use a load increment of 4e-4 Cn d per step (the
// convergence test shows halving it and the time step moves Fc by < 3 %).
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "file_text.hpp"
#include "strength_pins.hpp"

namespace cellbreak::dem {
namespace {

namespace fs = std::filesystem;

const meshes::Sample& sample_n100() {
  static const meshes::Sample s = [] {
    meshes::GeneratorParameters p;
    p.eta = 1.0;
    p.n_reference = 100;
    return meshes::generate_sample(p);
  }();
  return s;
}

BrazilianSettings test_settings(BondLaw law = BondLaw::kPlateau) {
  BrazilianSettings s = settings_from_sample(sample_n100());
  s.simulation.law = law;
  s.simulation.time_step = 1e-7;
  s.load_increment = 4e-4;
  s.write_files = false;
  return s;
}

struct CachedRun {
  meshes::Result result;
  BrazilianRunInfo info;
};

// Each configuration is run once per test binary.
const CachedRun& run_cached(const std::string& key, const BrazilianSettings& settings) {
  static std::map<std::string, CachedRun> cache;
  auto it = cache.find(key);
  if (it == cache.end()) {
    CachedRun r;
    r.result = run_brazilian_test(sample_n100(), "generated", settings, "", &r.info);
    it = cache.emplace(key, std::move(r)).first;
  }
  return it->second;
}

// Every .vtp of a DEM run's vtk/ directory named by its dem.pvd, with its arrays, and the
// .pvd through VTK's XML parser: one DataSet per .vtp, every file present.
void expect_complete_paraview_series(const fs::path& vtk, const meshes::Sample& sample) {
  const std::string pvd = testing::file_text(vtk / "dem.pvd");
  ASSERT_NE(pvd.find("Collection"), std::string::npos);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(vtk)) {
    if (entry.path().extension() != ".vtp") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    EXPECT_NE(pvd.find(name), std::string::npos) << name << " not in dem.pvd";
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(entry.path().c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    ASSERT_NE(data, nullptr);
    EXPECT_GT(data->GetNumberOfCells(), 0) << name;
    vtkCellData* cd = data->GetCellData();
    if (name.rfind("cells_", 0) == 0) {
      EXPECT_EQ(data->GetNumberOfCells(), static_cast<vtkIdType>(sample.cells.size()));
      for (const char* a : {"id", "fragment_id", "velocity"}) EXPECT_TRUE(cd->HasArray(a)) << a;
    } else if (name.rfind("bonds_", 0) == 0) {
      EXPECT_EQ(data->GetNumberOfCells(), static_cast<vtkIdType>(sample.bonds.size()));
      for (const char* a : {"f_n", "f_t", "state"}) EXPECT_TRUE(cd->HasArray(a)) << a;
    } else {
      for (const char* a : {"state", "w/Gc", "f_n", "f_t"}) EXPECT_TRUE(cd->HasArray(a)) << a;
    }
  }
  EXPECT_GE(files, 6);  // at least one frame and the peak frame, three files each
  EXPECT_EQ(files % 3, 0);
  // The .pvd through VTK's XML parser: one DataSet per .vtp, every file present.
  vtkNew<vtkXMLDataParser> parser;
  const std::string pvd_path = (vtk / "dem.pvd").string();
  parser->SetFileName(pvd_path.c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* collection = parser->GetRootElement()->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  EXPECT_EQ(collection->GetNumberOfNestedElements(), files);
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    const char* file = collection->GetNestedElement(k)->GetAttribute("file");
    ASSERT_NE(file, nullptr);
    EXPECT_TRUE(fs::exists(vtk / file)) << file;
    EXPECT_NE(collection->GetNestedElement(k)->GetAttribute("timestep"), nullptr);
  }
}

// One run to failure (with files) checked for strength, crack location, energy balance
// and ParaView files, then a second identical run for determinism: ctest runs each test
// in its own process, so the checks share these two runs rather than repeat them.
TEST(Brazilian, PlateauRunToFailureEta1N100) {
  const fs::path base = fs::temp_directory_path() / "cellbreak_dem_test";
  fs::remove_all(base);
  BrazilianSettings s = test_settings();
  s.write_files = true;
  s.output_every = 1000;
  CachedRun run;
  run.result = run_brazilian_test(sample_n100(), "generated", s, base / "a", &run.info);
  const meshes::Result& result = run.result;
  const meshes::Sample& sample = sample_n100();

  // Strength.
  ASSERT_TRUE(result.peak.found);
  const double sc = result.peak.sigma_c_over_cn;
  EXPECT_NEAR(sc, 2 * result.peak.force / (std::numbers::pi * 0.05 * 1e7), 1e-12);
  // Range [0.7, 1.6] (the paper finds about 1 on much finer samples; this N0 = 100 disk is
  // stronger, docs/dem.md "Why sigma_c/Cn > 1"). Its plastic mechanisms before the split lock
  // again at the load that started them (the load is held, docs/dem.md "Failure"); without the
  // hold the first of them ended the run at 1.224 at this load rate, and at 1.439-1.449 when
  // loaded 10-100 times slower, so the upper bound is that slow figure plus the 3 % solver-path
  // spread of the hold. Pinned: 1.4457, where the disk splits, within 2.5 % (its spread).
  EXPECT_GE(sc, 0.7);
  EXPECT_LE(sc, 1.6);
  pins::expect_pinned(sc, pins::kPlateauEta1Coarse);
  std::printf("[ figures  ] plateau: Fc = %.6g N, sigma_c/Cn = %.4f, %lld steps, %.1f mean it.\n",
              result.peak.force, sc, static_cast<long long>(run.info.steps),
              run.info.mean_iterations);

  // The plateau run fails when the cohesive bonds split the disk, after its plastic
  // mechanisms have locked again under the held load (docs/dem.md, "Failure"); the
  // dissipating bonds lie near the loaded diameter: w-weighted mean |x| below R/4.
  EXPECT_EQ(result.peak.criterion, meshes::FailureCriterion::kSplit);
  EXPECT_EQ(result.stop_reason, meshes::StopReason::kFailed);
  double sum = 0.0, weight = 0.0;
  for (std::size_t b = 0; b < sample.bonds.size(); ++b) {
    const meshes::Bond& bond = sample.bonds[b];
    const double w = run.info.w_at_end[b] * bond.length;
    sum += w * std::abs(0.5 * (sample.vertices[bond.v0].x + sample.vertices[bond.v1].x));
    weight += w;
  }
  ASSERT_GT(weight, 0.0);
  const double mean = sum / weight;
  std::printf("[ figures  ] %zu broken bonds, w-weighted mean |x| = %.3f R\n",
              run.info.broken_at_end.size(), mean / (0.5 * sample.diameter));
  EXPECT_LT(mean, 0.25 * 0.5 * sample.diameter);

  // Energy balance through failure: each term accumulated on its own.
  const meshes::Energies& e = result.energies;
  const double out = e.kinetic + e.bond_dissipation + e.friction_dissipation + e.impact_loss;
  std::printf(
      "[ figures  ] W = %.6g J, K = %.4g, bonds = %.4g, friction = %.4g, impact = %.4g, "
      "balance error %.2g\n",
      e.platen_work, e.kinetic, e.bond_dissipation, e.friction_dissipation, e.impact_loss,
      out / e.platen_work - 1.0);
  EXPECT_GT(e.platen_work, 0.0);
  EXPECT_GT(e.bond_dissipation, 0.0);
  EXPECT_NEAR(out / e.platen_work, 1.0, 0.01);

  expect_complete_paraview_series(base / "a" / "vtk", sample);

  // Determinism: the same input again gives the same bytes.
  run_brazilian_test(sample, "generated", s, base / "b");
  const std::string a = testing::file_text(base / "a" / "result.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, testing::file_text(base / "b" / "result.json"));
  EXPECT_EQ(testing::file_text(base / "a" / "curve.csv"),
            testing::file_text(base / "b" / "curve.csv"));
  fs::remove_all(base);
}

TEST(Brazilian, HalvingTimeStepAndLoadIncrementMovesFcLessThan3Percent) {
  const CachedRun& coarse = run_cached("plateau", test_settings());
  BrazilianSettings fine_settings = test_settings();
  fine_settings.simulation.time_step *= 0.5;
  fine_settings.load_increment *= 0.5;
  const CachedRun& fine = run_cached("plateau-half", fine_settings);
  const double change = std::abs(fine.result.peak.force / coarse.result.peak.force - 1.0);
  std::printf("[ figures  ] Fc %.6g (h, dF) -> %.6g (h/2, dF/2): %.2f %%\n",
              coarse.result.peak.force, fine.result.peak.force, 100 * change);
  EXPECT_LT(change, 0.03);
}

TEST(Brazilian, MohrBrittleRunsToFailure) {
  const CachedRun& r = run_cached("mohr", test_settings(BondLaw::kMohrBrittle));
  ASSERT_TRUE(r.result.peak.found);
  EXPECT_EQ(r.result.law, "mohr-brittle");
  int before = 0, tension = 0, shear = 0;
  for (const meshes::BondResult& b : r.result.bonds) {
    if (b.state != meshes::BondStateKind::kBroken) continue;
    ++before;
    EXPECT_GE(b.broke_at_load, 0.0);
    EXPECT_LE(b.broke_at_load, r.result.peak.force * (1 + 1e-12));
    tension += b.break_mode == "tension";
    shear += b.break_mode == "shear";
  }
  EXPECT_EQ(tension + shear, before);
  EXPECT_FALSE(r.info.broken_at_end.empty());
  // Pinned: 0.1929 within 16 %, the brittle law's spread on this sample (strength_pins.hpp).
  pins::expect_pinned(r.result.peak.sigma_c_over_cn, pins::kMohrEta1Coarse);
  std::printf(
      "[ figures  ] mohr-brittle: Fc = %.6g N, sigma_c/Cn = %.4f; %d bonds broken before "
      "the peak (%d tension, %d shear), %zu at the end\n",
      r.result.peak.force, r.result.peak.sigma_c_over_cn, before, tension, shear,
      r.info.broken_at_end.size());
}

}  // namespace
}  // namespace cellbreak::dem
