// The ParaView files are read back with VTK's own XML readers, arrays present and sized.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::meshes {
namespace {

// One directory per test: ctest runs the tests of this file in parallel processes.
std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() / (std::string("cellbreak_vtk_") + info->name());
}

TEST(VtkOutput, SampleVtpHasCellsBondsAndArrays) {
  const std::filesystem::path kDir = test_dir();
  const Sample s = testing::two_by_two_sample();
  write_sample_vtp(s, kDir / "sample.vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((kDir / "sample.vtp").c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  EXPECT_EQ(data->GetNumberOfPolys(), 4);
  EXPECT_EQ(data->GetNumberOfLines(), 4);
  EXPECT_EQ(data->GetNumberOfPoints(), 9);
  for (const char* name :
       {"kind", "id", "area", "aspect_ratio", "long_axis_angle", "length", "normal_angle"}) {
    ASSERT_NE(data->GetCellData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(data->GetCellData()->GetArray(name)->GetNumberOfTuples(), 8) << name;
  }
  // Lines come first in vtkPolyData's numbering: cell 4 is the first polygon, a square.
  EXPECT_DOUBLE_EQ(data->GetCellData()->GetArray("aspect_ratio")->GetTuple1(4), 1.0);
  EXPECT_DOUBLE_EQ(data->GetCellData()->GetArray("length")->GetTuple1(0), s.bonds[0].length);
  std::filesystem::remove_all(kDir);
}

TEST(VtkOutput, InterfacesAndPvd) {
  const std::filesystem::path kDir = test_dir();
  std::vector<InterfaceSegment> segments = {
      {{0, 0}, {1, 0}, 0, BondStateKind::kBroken, 1.0, -3.0, 0.5},
      {{1, 0}, {1, 1}, 1, BondStateKind::kIntact, 0.25, 4.0, -0.5}};
  write_interfaces_vtp(segments, kDir / "interfaces_0000.vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((kDir / "interfaces_0000.vtp").c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfLines(), 2);
  for (const char* name : {"bond", "state", "w/Gc", "f_n", "f_t"}) {
    ASSERT_NE(data->GetCellData()->GetArray(name), nullptr) << name;
  }
  EXPECT_EQ(data->GetCellData()->GetArray("state")->GetTuple1(0), 2.0);
  EXPECT_EQ(data->GetCellData()->GetArray("f_n")->GetTuple1(1), 4.0);

  write_pvd({{0.0, "interfaces_0000.vtp", 0}, {1.5, "interfaces_0001.vtp", 0}}, kDir / "x.pvd");
  std::ifstream in(kDir / "x.pvd");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("timestep=\"1.5\""), std::string::npos);
  EXPECT_NE(text.str().find("file=\"interfaces_0001.vtp\""), std::string::npos);
  std::filesystem::remove_all(kDir);
}

}  // namespace
}  // namespace cellbreak::meshes
