// A stand-in for `cellbreak dem|fem` in the campaign tests (the real solvers take minutes
// and are tested in their own modules): reads a sample.json and writes a result.json,
// curve.csv, an interfaces .vtp and a .pvd, all deterministic functions of the sample.
// Usage: compare_fake_solver METHOD SAMPLE -o DIR [--strength-factor F] [--sleep S]
//        [--fail-if-theta T] [--compliance-slope A] [--no-failure-if-ecn V]
//        [--unconverged-if-ecn U] [--platen-contacts 1] [--first-loss S]
// The outputs are those of synthetic_result.hpp, with the strength factor F + A Cn/E (the
// sample's E and Cn: a FEM departing linearly from the rigid limit F); at E/Cn = V the run
// has no failure (criterion none); with U every run records a measured integration check,
// over its bound at E/Cn = U and within it elsewhere.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <thread>

#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "synthetic_result.hpp"

namespace fs = std::filesystem;
using namespace cellbreak::meshes;

// The sample's top-most and bottom-most vertices on the platens, carrying the run's Fc: a
// contact set that `cellbreak limit` can solve, as a real run records one.
void add_platen_contacts(const Sample& sample, const fs::path& file) {
  Result r = read_result(file);
  int top = 0, bottom = 0;
  for (int v = 0; v < static_cast<int>(sample.vertices.size()); ++v) {
    if (sample.vertices[v].y > sample.vertices[top].y) top = v;
    if (sample.vertices[v].y < sample.vertices[bottom].y) bottom = v;
  }
  const auto cell_of = [&](int vertex) {
    for (int c = 0; c < static_cast<int>(sample.cells.size()); ++c)
      for (int v : sample.cells[c])
        if (v == vertex) return c;
    return -1;
  };
  const double f = r.peak.force;
  r.platen_contacts = {
      {Platen::kTop, top, cell_of(top), sample.vertices[top], {0.0, -f}},
      {Platen::kBottom, bottom, cell_of(bottom), sample.vertices[bottom], {0.0, f}}};
  write_result(r, file);
}

int main(int argc, char** argv) {
  if (argc < 5 || std::string(argv[3]) != "-o") {
    std::fprintf(stderr, "usage: compare_fake_solver METHOD SAMPLE -o DIR [options]\n");
    return 2;
  }
  const std::string method = argv[1];
  const fs::path sample_path = argv[2], dir = argv[4];
  double factor = 1.0, sleep_s = 0.0, fail_theta = -1.0, slope = 0.0, no_failure_ecn = -1.0;
  double unconverged_ecn = -1.0;
  bool contacts = false;
  bool first_loss = false;
  double first_loss_value = 0.0;
  for (int i = 5; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const double value = std::atof(argv[i + 1]);
    if (key == "--strength-factor")
      factor = value;
    else if (key == "--sleep")
      sleep_s = value;
    else if (key == "--fail-if-theta")
      fail_theta = value;
    else if (key == "--compliance-slope")
      slope = value;
    else if (key == "--no-failure-if-ecn")
      no_failure_ecn = value;
    else if (key == "--unconverged-if-ecn")
      unconverged_ecn = value;
    else if (key == "--platen-contacts")
      contacts = value != 0.0;
    else if (key == "--first-loss") {
      first_loss = true;
      first_loss_value = value;
    }
  }
  try {
    const Sample sample = read_sample(sample_path);
    const auto& g = sample.generation;
    if (std::abs(g.theta_deg - fail_theta) < 1e-9) {
      std::fprintf(stderr, "working...\nfake solver: asked to fail at theta %g\n", g.theta_deg);
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s));
    const double young_over_cn = sample.material.young / sample.material.cn;
    const bool failed = std::abs(young_over_cn - no_failure_ecn) > 1e-9 * young_over_cn;
    const bool unconverged = std::abs(young_over_cn - unconverged_ecn) <= 1e-9 * young_over_cn;
    const std::string integration =
        unconverged_ecn < 0 ? "" : (unconverged ? "unconverged" : "converged");
    cellbreak::compare::testing::write_synthetic_run(
        sample, sample_path, method, factor + slope / young_over_cn, dir, failed, integration);
    if (contacts) add_platen_contacts(sample, dir / "result.json");
    if (first_loss) {  // the DEM's record of its first loss of equilibrium, as given
      Result r = read_result(dir / "result.json");
      r.solver_statistics["first_loss"] = {
          {"step", 1}, {"force", 1.0}, {"sigma_c_over_cn", first_loss_value}};
      write_result(r, dir / "result.json");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake solver: %s\n", e.what());
    return 1;
  }
  return 0;
}
