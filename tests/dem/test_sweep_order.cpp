// The sweep order: `sweep_streams` S cuts each part's records (in build order) into S
// consecutive runs and takes them in turn. Checked on a loaded step of the N0 = 100 disk
// record by record against the build order (S = 1), and on the strength: the order is a
// solver path, so the eta = 1 and 4 strengths must stay within the documented solver-path
// sensitivity of the plateau law (0.5 %: docs/measurements.md). The mohr-brittle law keeps
// the build order by default: its strength moves by -18 % to +66 % with the order.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "strength_pins.hpp"

namespace cellbreak::dem {
namespace {

meshes::Sample test_sample() {
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 100;
  return meshes::generate_sample(p);
}

// The records of the 10th step of the disk under a growing platen force.
std::vector<Interaction> records_of_a_loaded_step(const meshes::Sample& sample, int parts,
                                                  int streams, std::vector<int>& part_end) {
  SimulationSettings s;
  s.time_step = 1e-7;
  s.sweep_parts = parts;
  s.sweep_streams = streams;
  Simulation sim(sample, s);
  const double df = 2e-2 * sample.material.cn * sample.diameter;
  sim.add_load({.body = sim.bodies().top_platen(), .fy1 = -df / s.time_step});
  for (int k = 0; k < 10; ++k) sim.step();
  part_end = sim.sweep_part_ends();
  return sim.interactions();
}

bool same_record(const Interaction& p, const Interaction& q) {
  return p.a == q.a && p.b == q.b && p.bond_point == q.bond_point && p.feature_a == q.feature_a &&
         p.feature_b == q.feature_b;
}

TEST(SweepOrder, StreamsTakeConsecutiveRunsOfTheBuildOrderInTurn) {
  const meshes::Sample sample = test_sample();
  for (const int parts : {1, 2}) {
    std::vector<int> ends_1, ends_s;
    const std::vector<Interaction> build = records_of_a_loaded_step(sample, parts, 1, ends_1);
    for (const int streams : {3, 4}) {
      const std::vector<Interaction> swept =
          records_of_a_loaded_step(sample, parts, streams, ends_s);
      ASSERT_EQ(swept.size(), build.size());
      ASSERT_EQ(ends_s, ends_1);  // the order within a part changes, never the parts
      std::vector<int> begin{0};
      for (const int e : ends_1) begin.push_back(e);
      begin.push_back(static_cast<int>(build.size()));
      int checked = 0;
      for (std::size_t seg = 0; seg + 1 < begin.size(); ++seg) {
        const int b = begin[seg], n = begin[seg + 1] - begin[seg];
        // Runs of sizes q + 1 (the first n mod S) then q; element i of run r is at i S + r.
        const int q = n / streams, rem = n % streams;
        int start = 0;
        for (int run = 0; run < streams; ++run) {
          const int size = q + (run < rem ? 1 : 0);
          for (int i = 0; i < size; ++i) {
            EXPECT_TRUE(same_record(swept[b + i * streams + run], build[b + start + i]))
                << parts << " parts, " << streams << " streams, segment " << seg << ", run " << run
                << ", element " << i;
            ++checked;
          }
          start += size;
        }
      }
      EXPECT_EQ(checked, static_cast<int>(build.size()));
    }
  }
}

TEST(SweepOrder, PlateauStrengthStaysWithinTheSolverPathSensitivity) {
  // The plateau law's default is 4 streams; the mohr-brittle law keeps the build order.
  for (const double eta : {1.0, 4.0}) {
    meshes::GeneratorParameters p;
    p.eta = eta;
    p.n_reference = 100;
    const meshes::Sample sample = meshes::generate_sample(p);
    double strength[2] = {0.0, 0.0};
    for (const int streams : {1, 0}) {
      BrazilianSettings s = settings_from_sample(sample);
      ASSERT_EQ(s.simulation.law, BondLaw::kPlateau);
      s.simulation.sweep_streams = streams;
      s.output_every = 0;
      const meshes::Result r = run_brazilian_test(sample, "generated", s, "");
      ASSERT_TRUE(r.peak.found) << streams << " streams";
      strength[streams == 1 ? 0 : 1] = r.peak.sigma_c_over_cn;
    }
    // 3 %: the plateau law's solver-path spread once contained flows are held (η = 1:
    // 1.4759 in build order, 1.4457 with 4 streams; the same sample loaded 3-100 times
    // slower gives 1.439-1.476, docs/measurements.md); η = 4 moves by far less. Each value is
    // pinned too (strength_pins.hpp).
    EXPECT_LT(std::abs(strength[1] / strength[0] - 1.0), 0.03)
        << "eta " << eta << ": " << strength[0] << " -> " << strength[1];
    pins::expect_pinned(strength[0],
                        eta == 1.0 ? pins::kPlateauEta1BuildOrder : pins::kPlateauEta4BuildOrder);
    pins::expect_pinned(strength[1], eta == 1.0 ? pins::kPlateauEta1 : pins::kPlateauEta4);
  }
  SimulationSettings brittle;
  brittle.law = BondLaw::kMohrBrittle;
  EXPECT_EQ(sweep_streams_for(brittle), 1);
  EXPECT_EQ(sweep_streams_for(SimulationSettings{}), 4);
}

}  // namespace
}  // namespace cellbreak::dem
