// One bond-force convention in both methods (meshes/bond_force.hpp, docs/design.md "Sign
// conventions"), checked on one sheared bond through the `cellbreak dem` and `cellbreak fem`
// CLIs (CELLBREAK_EXE): result.json's f_n, f_t against the closed form of the statics, against
// each other, and against the interfaces .vtp arrays (per unit length of edge).
//
// The sample: the regular m-gon of the disk (m = 24, vertex k at angle 2 pi k / m, so vertex
// 6 is the highest point (0, R) and vertex 18 the lowest (0, -R)) cut along the diameter from
// vertex 2 (angle alpha = 30 degrees) to vertex 14 (alpha + 180 degrees). Cell 0 is the lower
// half, cell 1 the upper half; the bond (cell_i = 0, cell_j = 1) runs v0 = vertex 2 ->
// v1 = vertex 14 (counter-clockwise around cell 0), so its normal from cell_i to cell_j is
// n = (-sin alpha, cos alpha) and t = n turned +90 degrees = (-cos alpha, -sin alpha).
//
// Statics: the top platen pushes the upper half down with P at (0, R); the bottom platen
// holds the lower half at (0, -R), both on the vertical line x = 0. The lower half is in
// equilibrium under the bottom reaction (0, +P) and the force of the upper half on it, which
// must therefore be (0, -P) (acting on x = 0, i.e. through the bond's midpoint). The force on
// cell_j (upper) by cell_i (lower) is its opposite, f = (0, +P), so
//   f_n = f.n = P cos(alpha) > 0 (compression),  f_t = f.t = -P sin(alpha),
// and f_t / f_n = -tan(alpha). (Swapping the labels turns both n and f by 180 degrees: f_n and
// f_t are unchanged.) P is each method's bottom reaction at the state result.json describes.
//
// Tolerances (relative to P). DEM: rigid cells and a rigid intact bond, so the lower cell's
// balance holds to the NLGS tolerance (1e-5): 1 %. FEM: the discrete balance holds to the
// Newton tolerance, but the bulk is elastic and the platen contact is a small patch of a few
// faces, in which friction can leave a net horizontal force on a mesh that is not symmetric
// about x = 0 (the cut is tilted): 2 %. Both measured within 1e-5 (they print their figures).
// The .vtp: the DEM writes one segment per bond (f / length, the same numbers: 1e-9); the FEM
// one per pair of faces, whose length-weighted mean is the bond's force per unit length
// (segments in current coordinates, strains ~1e-6: 1e-4). Each method runs once for the
// whole suite (a few seconds): DEM 50 load steps, FEM the probe and two load steps.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../support/csv_rows.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak {
namespace {

namespace fs = std::filesystem;

constexpr int kSegments = 24;  // boundary polygon sides
constexpr int kCutVertex = 2;  // vertex at alpha = 2 * 360 / 24 = 30 degrees
constexpr double kAlpha = 2.0 * std::numbers::pi * kCutVertex / kSegments;

// The disk of diameter d cut along the diameter through vertices kCutVertex and
// kCutVertex + m / 2: cell 0 below the cut, cell 1 above, one bond.
meshes::Sample split_disk_sample(double diameter) {
  meshes::Sample s;
  s.diameter = diameter;
  const double r = 0.5 * diameter;
  for (int k = 0; k < kSegments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSegments;
    s.vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const int far = kCutVertex + kSegments / 2;
  std::vector<int> lower, upper;
  for (int k = far; k <= kCutVertex + kSegments; ++k) lower.push_back(k % kSegments);
  for (int k = kCutVertex; k <= far; ++k) upper.push_back(k);
  s.cells = {lower, upper};
  const meshes::Vec2 a = s.vertices[kCutVertex], b = s.vertices[far];
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  s.bonds = {{0, 1, kCutVertex, far, length, {(b.y - a.y) / length, -(b.x - a.x) / length}}};
  s.generation.boundary_segments = kSegments;
  s.generation.n_cells = 2;
  s.generation.total_bond_length = length;
  s.generation.reference_bond_length = length;
  return s;
}

// Length-weighted mean of f_n and f_t over the .vtp segments of bond 0, and their length.
struct SegmentMean {
  double f_n = 0.0;
  double f_t = 0.0;
  double length = 0.0;
  int segments = 0;
};

SegmentMean bond_segments(const fs::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* lines = reader->GetOutput();
  SegmentMean m;
  if (lines == nullptr) return m;
  vtkDataArray* bond = lines->GetCellData()->GetArray("bond");
  vtkDataArray* f_n = lines->GetCellData()->GetArray("f_n");
  vtkDataArray* f_t = lines->GetCellData()->GetArray("f_t");
  if (bond == nullptr || f_n == nullptr || f_t == nullptr) return m;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
    if (bond->GetComponent(c, 0) != 0.0) continue;
    double p[3], q[3];
    vtkIdList* ids = lines->GetCell(c)->GetPointIds();
    lines->GetPoint(ids->GetId(0), p);
    lines->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), q);
    const double l = std::hypot(q[0] - p[0], q[1] - p[1]);
    m.f_n += f_n->GetComponent(c, 0) * l;
    m.f_t += f_t->GetComponent(c, 0) * l;
    m.length += l;
    ++m.segments;
  }
  if (m.length > 0.0) {
    m.f_n /= m.length;
    m.f_t /= m.length;
  }
  return m;
}

// One method's answer for the bond: result.json's bond, the bottom reaction P of the state it
// describes (from curve.csv), and the length-weighted .vtp values of that state.
struct MethodBond {
  int status = -1;
  std::string log;  // the CLI's output
  meshes::BondResult bond;
  double p = 0.0;
  SegmentMean vtp;
  bool complete = false;  // every file was there and held one bond
};

// `cellbreak <method> sample -o dir <args>`; exit status.
int run_cli(const std::string& exe, const std::string& method, const fs::path& sample,
            const fs::path& out, const std::string& args) {
  const std::string cmd = exe + " " + method + " " + sample.string() + " -o " + out.string() + " " +
                          args + " > " + out.string() + ".log 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Reads a run: result.json's one bond, P from curve.csv row peak.step (row i is step i) column
// `bottom_column`, and the given interfaces file.
MethodBond read_run(const fs::path& out, int status, int bottom_column,
                    const std::string& interfaces_of_step_format) {
  MethodBond m;
  m.status = status;
  std::ifstream log(out.string() + ".log");
  std::stringstream text;
  text << log.rdbuf();
  m.log = text.str();
  if (status != 0 || !fs::exists(out / "result.json")) return m;
  const meshes::Result r = meshes::read_result(out / "result.json");
  const auto curve = cellbreak::testing::read_csv_rows(out / "curve.csv");
  if (r.bonds.size() != 1 || r.peak.step < 0 || r.peak.step >= static_cast<int>(curve.size()))
    return m;
  m.bond = r.bonds[0];
  m.p = curve[static_cast<std::size_t>(r.peak.step)][static_cast<std::size_t>(bottom_column)];
  char name[64];
  std::snprintf(name, sizeof name, interfaces_of_step_format.c_str(), r.peak.step);
  if (!fs::exists(out / "vtk" / name)) return m;
  m.vtp = bond_segments(out / "vtk" / name);
  m.complete = true;
  return m;
}

class BondForceConvention : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const char* exe = std::getenv("CELLBREAK_EXE");
    if (exe == nullptr) return;
    // One directory per test process: ctest runs the tests of this suite in parallel.
    const fs::path dir = fs::temp_directory_path() /
                         ("cellbreak_bond_force_convention_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    sample_ = split_disk_sample(0.05);
    meshes::write_sample(sample_, dir / "split_disk.json");
    // DEM: 50 load steps of 1e-4 Cn d, P ~ 2.5 kN against a bond strength Cn L = 500 kN. The
    // state described is the last equilibrium step; with --output-every 0 its frame is the
    // only one written (interfaces_0000.vtp).
    const int dem_status = run_cli(exe, "dem", dir / "split_disk.json", dir / "dem",
                                   "--max-steps 50 --output-every 0 -q");
    dem_ = read_run(dir / "dem", dem_status, 5, "interfaces_0000.vtp");
    dem_single_frame_ = !fs::exists(dir / "dem" / "vtk" / "interfaces_0001.vtp");
    // FEM: the elastic probe and two load steps (P ~ 8 kN), the force still rising: the state
    // described is the last step, and interfaces_<step>.vtp is written for it.
    const int fem_status =
        run_cli(exe, "fem", dir / "split_disk.json", dir / "fem", "--max-steps 3 --output-every 0");
    fem_ = read_run(dir / "fem", fem_status, 3, "interfaces_%04d.vtp");
    fs::remove_all(dir);
    ran_ = true;
  }
  void SetUp() override {
    if (!ran_) GTEST_SKIP() << "CELLBREAK_EXE not set";
  }

  static double bond_length() { return sample_.bonds[0].length; }

  static inline bool ran_ = false;
  static inline meshes::Sample sample_;
  static inline MethodBond dem_;
  static inline MethodBond fem_;
  static inline bool dem_single_frame_ = false;
};

// result.json against the closed form: the force on cell_j (the upper half) by cell_i is
// (0, +P), f_n = P cos(alpha) > 0, f_t = -P sin(alpha).
void expect_statics(const char* method, const MethodBond& m, double tolerance) {
  ASSERT_EQ(m.status, 0) << method << ": " << m.log;
  ASSERT_TRUE(m.complete) << method << ": result.json, curve.csv or the .vtp missing or wrong";
  ASSERT_GT(m.p, 0.0);
  const double p = m.p, fn = p * std::cos(kAlpha), ft = -p * std::sin(kAlpha);
  std::printf(
      "%s: P = %.6g N; f_n = %.6g N (P cos a = %.6g, %+.1e), f_t = %.6g N (-P sin a = %.6g, "
      "%+.1e), force on cell j = (%.2e, %.6g) N\n",
      method, p, m.bond.f_n, fn, m.bond.f_n / fn - 1.0, m.bond.f_t, ft, m.bond.f_t / ft - 1.0,
      m.bond.force.x, m.bond.force.y);
  EXPECT_EQ(m.bond.cell_i, 0);
  EXPECT_EQ(m.bond.cell_j, 1);
  EXPECT_EQ(m.bond.state, meshes::BondStateKind::kIntact);  // far below rupture
  EXPECT_NEAR(m.bond.force.x, 0.0, tolerance * p);
  EXPECT_NEAR(m.bond.force.y, p, tolerance * p);
  EXPECT_NEAR(m.bond.f_n, fn, tolerance * p);
  EXPECT_NEAR(m.bond.f_t, ft, tolerance * p);
  EXPECT_GT(m.bond.f_n, 0.0);  // compression
  EXPECT_LT(m.bond.f_t, 0.0);
  EXPECT_NEAR(m.bond.f_t / m.bond.f_n, -std::tan(kAlpha), 2.0 * tolerance);
}

// The interfaces .vtp of the same state: result.json's f_n, f_t per unit length of edge.
void expect_vtp_per_length(const char* method, const MethodBond& m, double length,
                           double tolerance) {
  ASSERT_TRUE(m.complete) << method;
  std::printf(
      "%s: interfaces .vtp over %d segment(s): f_n = %.6g N/m (result / L = %.6g), "
      "f_t = %.6g N/m (result / L = %.6g)\n",
      method, m.vtp.segments, m.vtp.f_n, m.bond.f_n / length, m.vtp.f_t, m.bond.f_t / length);
  EXPECT_GE(m.vtp.segments, 1);
  EXPECT_NEAR(m.vtp.length, length, 1e-4 * length);
  const double scale = m.p / length;
  EXPECT_NEAR(m.vtp.f_n, m.bond.f_n / length, tolerance * scale);
  EXPECT_NEAR(m.vtp.f_t, m.bond.f_t / length, tolerance * scale);
}

TEST_F(BondForceConvention, DemResultMatchesTheStatics) {
  expect_statics("dem", dem_, 0.01);
}

TEST_F(BondForceConvention, DemInterfacesVtpIsTheResultPerUnitLength) {
  EXPECT_TRUE(dem_single_frame_);  // --output-every 0: the frame of the state described only
  expect_vtp_per_length("dem", dem_, bond_length(), 1e-9);
}

TEST_F(BondForceConvention, FemResultMatchesTheStatics) {
  expect_statics("fem", fem_, 0.02);
}

// Disabled until the FEM's interfaces .vtp follows the convention: on main its f_t is the
// solver's tau, the t-component of the traction on cell_i (fem/src/cohesive_model.cpp,
// interface_segments: `s.f_t = tau / length`), i.e. -f_t of the convention (measured: f_n
// right, f_t = -result f_t / L). Enable it with that one-line fix (`-tau / length`).
TEST_F(BondForceConvention, FemInterfacesVtpIsTheResultPerUnitLength) {
  expect_vtp_per_length("fem", fem_, bond_length(), 1e-4);
  ASSERT_TRUE(dem_.complete);  // and so the same f_t / f_n as the DEM's .vtp
  EXPECT_NEAR(dem_.vtp.f_t / dem_.vtp.f_n, fem_.vtp.f_t / fem_.vtp.f_n, 0.06);
}

// Against each other: the same components per unit load, hence the same signs and the same
// ratio f_t / f_n = -tan(alpha).
TEST_F(BondForceConvention, BothMethodsGiveTheSameComponentsPerUnitLoad) {
  ASSERT_TRUE(dem_.complete && fem_.complete);
  ASSERT_GT(dem_.p, 0.0);
  ASSERT_GT(fem_.p, 0.0);
  EXPECT_NEAR(dem_.bond.f_n / dem_.p, fem_.bond.f_n / fem_.p, 0.03);
  EXPECT_NEAR(dem_.bond.f_t / dem_.p, fem_.bond.f_t / fem_.p, 0.03);
  EXPECT_NEAR(dem_.bond.f_t / dem_.bond.f_n, fem_.bond.f_t / fem_.bond.f_n, 0.06);
}

}  // namespace
}  // namespace cellbreak
