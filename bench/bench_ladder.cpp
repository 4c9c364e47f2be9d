// The verification ladder's table (docs/verification-ladder.md): for each rung the hand value
// of the rigid-plastic limit load, the DEM's and the FEM's at E/Cn = 5e3, 5e4, 5e5, and their
// relative errors; the FEM columns also with IMPL-EX (the disk's integration), whose overshoot
// at first full yield the implicit rows do not have. A main() that prints figures (not run by
// ctest).
// Usage: bench_ladder [STEPS_TO_PEAK [MAX_STEPS [OUT_DIR]]]   (FEM Brazilian rung; defaults
// 320 2000, nothing written; with OUT_DIR the Brazilian runs write their files there)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/fem/fem_runs.hpp"
#include "ladder_dem.hpp"
#include "ladder_fem.hpp"
#include "ladder_samples.hpp"

namespace {

using namespace cellbreak;

void row(const char* rung, const char* unit, double hand, double dem, const double fem[3],
         const char* note) {
  std::printf("%-22s %-10s %9.6f  %9.6f %+8.3f%%", rung, unit, 1.0, dem / hand,
              100 * (dem / hand - 1));
  for (int k = 0; k < 3; ++k)
    std::printf("  %9.6f %+8.3f%%", fem[k] / hand, 100 * (fem[k] / hand - 1));
  std::printf("  %s\n", note);
}

}  // namespace

int main(int argc, char** argv) {
  const fem::MpiSession mpi;
  fem::FemParameters brazilian;
  if (argc > 1) brazilian.steps_to_peak = std::atoi(argv[1]);
  if (argc > 2) brazilian.max_steps = std::atoi(argv[2]);
  const std::filesystem::path out = argc > 3 ? argv[3] : "";
  const double ratios[3] = {5e3, 5e4, 5e5};
  const double side_dem = 5e-3, side_fem = 1e-3;
  if (mpi.rank() == 0)
    std::printf("%-22s %-10s %9s  %20s  %20s  %20s  %20s\n", "rung", "unit", "hand", "DEM",
                "FEM E/Cn=5e3", "FEM E/Cn=5e4", "FEM E/Cn=5e5");

  const meshes::Material m;
  meshes::Material ms = m;  // the shear rung: Ct = Cn / 2
  ms.ct = 0.5 * m.cn;
  const double dem_tension = testing::dem_column_limit(testing::ColumnLoading::kTension, side_dem,
                                                       m, 0.5 * m.cn * side_dem, 5e7);
  const double dem_shear = testing::dem_column_limit(testing::ColumnLoading::kShear, side_dem, ms,
                                                     0.5 * ms.ct * side_dem, 2.5e7);
  // implicit: the reference; IMPL-EX (the disk's integration) at 200 steps and at the
  // Brazilian driver's nominal step, 1/320 of the elastic displacement at the cap
  struct Variant {
    const char* integration;
    int steps;
  };
  for (const Variant v :
       {Variant{"implicit", 200}, Variant{"implex", 200}, Variant{"implex", 12800}}) {
    fem::FemParameters p;
    p.integration = v.integration;
    for (const bool tension : {true, false}) {
      const meshes::Material& mat = tension ? m : ms;
      double fem[3];
      for (int k = 0; k < 3; ++k) {
        meshes::Material mk = mat;
        mk.young = ratios[k] * mat.cn;
        const auto loading =
            tension ? testing::FemColumnLoading::kTension : testing::FemColumnLoading::kShear;
        fem[k] = testing::fem_column_limit(loading, side_fem, mk, p, 40, v.steps).limit / side_fem *
                 side_dem;  // per the DEM's L
      }
      const std::string note =
          std::string("FEM ") + v.integration + ", " + std::to_string(v.steps) + " steps";
      if (mpi.rank() == 0)
        row(tension ? "column tension" : "column shear Ct=Cn/2", tension ? "Cn L" : "Ct L",
            (tension ? mat.cn : mat.ct) * side_dem, tension ? dem_tension : dem_shear, fem,
            note.c_str());
    }
  }
  {  // the 4-gon disk on a vertex cut by the chord tan(alpha) = 1/2
    const meshes::Sample s = testing::diamond_chord_sample();
    const double hand = testing::diamond_chord_strength(s);
    dem::BrazilianSettings ds = dem::settings_from_sample(s);
    ds.write_files = !out.empty();
    ds.output_every = 0;
    const meshes::Result dr =
        dem::run_brazilian_test(s, "ladder", ds, out.empty() ? out : out / "dem");
    double fem[3];
    std::string stops;
    for (int k = 0; k < 3; ++k) {
      meshes::Sample sk = s;
      sk.material.young = ratios[k] * s.material.cn;
      const std::filesystem::path dir =
          out.empty() ? out : out / ("fem_" + std::to_string(static_cast<int>(ratios[k])));
      const meshes::Result fr = fem::run_brazilian(sk, brazilian, dir, "ladder");
      fem[k] = fr.peak.force;
      stops += std::string(k ? ", " : "") + meshes::to_string(fr.stop_reason) + " after " +
               std::to_string(fr.solver_statistics.at("load_steps").get<int>());
    }
    const std::string note = "DEM " + std::string(meshes::to_string(dr.stop_reason)) +
                             "; FEM steps-to-peak " + std::to_string(brazilian.steps_to_peak) +
                             ": " + stops;
    if (mpi.rank() == 0)
      row("diamond chord k=1/2", "5/3 Ct d", hand, dr.peak.force, fem, note.c_str());
  }
  return 0;
}
