// The sample generator (docs/meshes.md, Generation 1-7): tiling of the boundary polygon,
// strictly convex CCW cells, bond list = interior edges, eta within 3 % of the target,
// total bond length within 1 % of the eta = 1 reference, rotation by theta, determinism,
// parameter errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "generated_samples.hpp"

namespace cellbreak::meshes {
namespace {

using testing::generated_sample;

// Area of the regular M-gon of circumradius R: (M/2) R^2 sin(2 pi / M).
double boundary_polygon_area(const Sample& s) {
  const double r = 0.5 * s.diameter;
  const int m = s.generation.boundary_segments;
  return 0.5 * m * r * r * std::sin(2.0 * std::numbers::pi / m);
}

// Distance from p to the nearest side line of the (rotated) boundary polygon.
double distance_to_boundary(const Sample& s, Vec2 p) {
  const double r = 0.5 * s.diameter;
  const int m = s.generation.boundary_segments;
  const double theta = s.generation.theta_deg * std::numbers::pi / 180.0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m; ++k) {
    const double a0 = theta + 2.0 * std::numbers::pi * k / m;
    const double a1 = theta + 2.0 * std::numbers::pi * (k + 1) / m;
    const Vec2 q0{r * std::cos(a0), r * std::sin(a0)};
    const Vec2 q1{r * std::cos(a1), r * std::sin(a1)};
    best = std::min(best, std::abs(cross(q1 - q0, p - q0)) / norm(q1 - q0));
  }
  return best;
}

// eta recomputed here: mean(L) / mean(h) along the principal axes of the summed second
// moments of the cells (exact for aligned rectangles).
double recomputed_eta(const Sample& s) {
  SecondMoment total;
  std::vector<SecondMoment> j;
  std::vector<double> area;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const std::vector<Vec2> p = cell_polygon(s, static_cast<int>(c));
    j.push_back(second_moment(p));
    area.push_back(signed_area(p));
    total.jxx += j.back().jxx;
    total.jyy += j.back().jyy;
    total.jxy += j.back().jxy;
  }
  const double phi = 0.5 * std::atan2(2.0 * total.jxy, total.jxx - total.jyy);
  const double c = std::cos(phi);
  const double d = std::sin(phi);
  double long_sum = 0.0;
  double short_sum = 0.0;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const double along = j[k].jxx * c * c + 2.0 * j[k].jxy * c * d + j[k].jyy * d * d;
    const double across = j[k].jxx * d * d - 2.0 * j[k].jxy * c * d + j[k].jyy * c * c;
    long_sum += std::sqrt(12.0 * along / area[k]);
    short_sum += std::sqrt(12.0 * across / area[k]);
  }
  return long_sum / short_sum;
}

// Mean long-axis direction of the cells, axial average (doubled angles), in degrees.
double mean_long_axis_deg(const Sample& s) {
  double cx = 0.0;
  double cy = 0.0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const CellShape shape = cell_shape(cell_polygon(s, static_cast<int>(c)));
    cx += std::cos(2.0 * shape.long_axis_angle);
    cy += std::sin(2.0 * shape.long_axis_angle);
  }
  return 0.5 * std::atan2(cy, cx) * 180.0 / std::numbers::pi;
}

double total_bond_length(const Sample& s) {
  double total = 0.0;
  for (const Bond& b : s.bonds) total += b.length;
  return total;
}

struct EdgeUse {
  int cell;
  int from;
  int to;
};

// Undirected edge -> its uses by cells.
std::map<std::pair<int, int>, std::vector<EdgeUse>> edge_uses(const Sample& s) {
  std::map<std::pair<int, int>, std::vector<EdgeUse>> uses;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const auto& cell = s.cells[c];
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const int a = cell[k];
      const int b = cell[(k + 1) % cell.size()];
      uses[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(c), a, b});
    }
  }
  return uses;
}

void expect_tiling(const Sample& s) {
  double area = 0.0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    area += signed_area(cell_polygon(s, static_cast<int>(c)));
  }
  // Relative 1e-12: the sum of N cell areas, each exact to a few ulps.
  EXPECT_NEAR(area / boundary_polygon_area(s), 1.0, 1e-12);

  // No overlaps: each edge is used once (boundary) or by two different cells in opposite
  // directions; no directed edge twice.
  const double r = 0.5 * s.diameter;
  int boundary_edges = 0;
  for (const auto& [key, uses] : edge_uses(s)) {
    ASSERT_LE(uses.size(), 2u);
    if (uses.size() == 2) {
      EXPECT_NE(uses[0].cell, uses[1].cell);
      EXPECT_EQ(uses[0].from, uses[1].to);
      EXPECT_EQ(uses[0].to, uses[1].from);
    } else {
      ++boundary_edges;
      // A boundary edge lies on the boundary polygon (both ends within round-off of a side).
      EXPECT_LT(distance_to_boundary(s, s.vertices[static_cast<std::size_t>(key.first)]),
                1e-12 * r);
      EXPECT_LT(distance_to_boundary(s, s.vertices[static_cast<std::size_t>(key.second)]),
                1e-12 * r);
    }
  }
  EXPECT_GE(boundary_edges, s.generation.boundary_segments);
  for (const Vec2 v : s.vertices) EXPECT_LE(norm(v), r * (1.0 + 1e-12));
}

void expect_strictly_convex_cells(const Sample& s) {
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const std::vector<Vec2> p = cell_polygon(s, static_cast<int>(c));
    EXPECT_GT(signed_area(p), 0.0) << "cell " << c;
    EXPECT_TRUE(is_strictly_convex_ccw(p, 1e-9)) << "cell " << c;
  }
}

void expect_no_short_edge(const Sample& s) {
  // docs/meshes.md, Generation 5: no edge below 1 % of the mean edge length (the mean is
  // taken before the collapse, which shortens it by much less than the 2 % margin used here).
  double total = 0.0;
  double shortest = std::numeric_limits<double>::infinity();
  const auto uses = edge_uses(s);
  for (const auto& [key, use] : uses) {
    const double l = norm(s.vertices[static_cast<std::size_t>(key.second)] -
                          s.vertices[static_cast<std::size_t>(key.first)]);
    total += l;
    shortest = std::min(shortest, l);
  }
  EXPECT_GE(shortest, 0.0098 * total / static_cast<double>(uses.size()));
}

void expect_bonds_on_interior_edges(const Sample& s) {
  const auto uses = edge_uses(s);
  std::set<std::pair<int, int>> interior;
  for (const auto& [key, use] : uses) {
    if (use.size() == 2) interior.insert(key);
  }
  std::set<std::pair<int, int>> bonded;
  std::vector<Vec2> centroids;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    centroids.push_back(centroid(cell_polygon(s, static_cast<int>(c))));
  }
  for (const Bond& b : s.bonds) {
    const std::pair<int, int> key{std::min(b.v0, b.v1), std::max(b.v0, b.v1)};
    EXPECT_TRUE(bonded.insert(key).second) << "duplicate bond";
    ASSERT_TRUE(interior.contains(key)) << "bond on a boundary edge or on no edge";
    EXPECT_LT(b.cell_i, b.cell_j);
    const auto& use = uses.at(key);
    const EdgeUse& ui = use[0].cell == b.cell_i ? use[0] : use[1];
    const EdgeUse& uj = use[0].cell == b.cell_i ? use[1] : use[0];
    EXPECT_EQ(ui.cell, b.cell_i);
    EXPECT_EQ(uj.cell, b.cell_j);
    EXPECT_EQ(ui.from, b.v0);  // v0 -> v1 counter-clockwise around cell_i
    EXPECT_EQ(ui.to, b.v1);
    const Vec2 d =
        s.vertices[static_cast<std::size_t>(b.v1)] - s.vertices[static_cast<std::size_t>(b.v0)];
    EXPECT_NEAR(b.length / norm(d), 1.0, 1e-15);
    EXPECT_NEAR(norm(b.normal), 1.0, 1e-15);
    EXPECT_NEAR(dot(b.normal, d) / norm(d), 0.0, 1e-15);
    EXPECT_GT(dot(b.normal, centroids[static_cast<std::size_t>(b.cell_j)] -
                                centroids[static_cast<std::size_t>(b.cell_i)]),
              0.0);
  }
  EXPECT_EQ(bonded, interior);
  EXPECT_NEAR(s.generation.total_bond_length / total_bond_length(s), 1.0, 1e-15);
}

class GeneratedSample : public ::testing::TestWithParam<std::pair<int, double>> {
 protected:
  const Sample& sample() const { return generated_sample(GetParam().first, GetParam().second); }
};

// Each test generates its samples once per process; ctest runs every test in its own
// process, so the checks of one sample are grouped into two tests.
TEST_P(GeneratedSample, TilesTheDiskWithConvexCellsAndBondsEveryInteriorEdge) {
  const Sample& s = sample();
  expect_tiling(s);
  expect_strictly_convex_cells(s);
  expect_no_short_edge(s);
  expect_bonds_on_interior_edges(s);
}

TEST_P(GeneratedSample, HitsEtaAndTheReferenceBondLengthAndRecordsIt) {
  const Sample& s = sample();
  const double eta = recomputed_eta(s);
  EXPECT_NEAR(eta / s.generation.eta_measured, 1.0, 1e-12);
  EXPECT_NEAR(eta / GetParam().second, 1.0, 0.03);
  std::printf("N0 = %d eta = %.0f: measured %.4f, s = %.4f, N = %d, B/B0 = %.4f\n",
              GetParam().first, GetParam().second, eta, s.generation.stretch, s.generation.n_cells,
              total_bond_length(s) / s.generation.reference_bond_length);

  // Equal surface energy: B within 1 % of the eta = 1 sample's.
  const Sample& reference = generated_sample(GetParam().first, 1.0);
  EXPECT_NEAR(s.generation.reference_bond_length / total_bond_length(reference), 1.0, 1e-12);
  EXPECT_NEAR(total_bond_length(s) / total_bond_length(reference), 1.0, 0.01);

  const Generation& g = s.generation;
  const GeneratorParameters defaults;
  EXPECT_EQ(g.eta_target, GetParam().second);
  EXPECT_EQ(g.n_reference, GetParam().first);
  EXPECT_EQ(g.n_cells, static_cast<int>(s.cells.size()));
  EXPECT_EQ(g.seed, defaults.seed);
  EXPECT_EQ(g.configuration, 0);
  EXPECT_EQ(g.theta_deg, 0.0);
  EXPECT_EQ(g.lloyd_iterations, defaults.lloyd_iterations);
  EXPECT_EQ(g.boundary_segments, defaults.boundary_segments);
  EXPECT_GE(g.stretch, 1.0);
  if (GetParam().second == 1.0) {
    EXPECT_EQ(g.stretch, 1.0);
    EXPECT_EQ(g.n_cells, g.n_reference);
  }
  EXPECT_EQ(s.diameter, defaults.diameter);
}

INSTANTIATE_TEST_SUITE_P(EtaOneToSix, GeneratedSample,
                         ::testing::Values(std::pair{100, 1.0}, std::pair{100, 2.0},
                                           std::pair{100, 3.0}, std::pair{100, 4.0},
                                           std::pair{100, 5.0}, std::pair{100, 6.0},
                                           std::pair{400, 1.0}, std::pair{400, 2.0},
                                           std::pair{400, 3.0}, std::pair{400, 4.0},
                                           std::pair{400, 5.0}, std::pair{400, 6.0}));

TEST(SampleGenerator, RotationByThirtyDegreesTurnsTheLongAxesAndKeepsSizes) {
  const Sample& upright = generated_sample(100, 3.0, 0.0);
  const Sample& turned = generated_sample(100, 3.0, 30.0);
  // At theta = 0 the long axes are vertical (along the load).
  const double a0 = mean_long_axis_deg(upright);
  EXPECT_NEAR(std::abs(a0), 90.0, 1.0);
  double turn = mean_long_axis_deg(turned) - a0;
  turn -= 180.0 * std::round(turn / 180.0);  // axial directions: modulo 180 degrees
  EXPECT_NEAR(turn, -30.0, 1.0);             // clockwise: the long axis goes to 90 - 30 degrees
  ASSERT_EQ(upright.cells, turned.cells);
  ASSERT_EQ(upright.bonds.size(), turned.bonds.size());
  for (std::size_t c = 0; c < upright.cells.size(); ++c) {
    const CellShape u = cell_shape(cell_polygon(upright, static_cast<int>(c)));
    const CellShape t = cell_shape(cell_polygon(turned, static_cast<int>(c)));
    EXPECT_NEAR(t.area / u.area, 1.0, 1e-12);
    EXPECT_NEAR(t.long_size / u.long_size, 1.0, 1e-12);
    EXPECT_NEAR(t.short_size / u.short_size, 1.0, 1e-12);
  }
  for (std::size_t k = 0; k < upright.bonds.size(); ++k) {
    EXPECT_NEAR(turned.bonds[k].length / upright.bonds[k].length, 1.0, 1e-12);
  }
  EXPECT_EQ(turned.generation.theta_deg, 30.0);
  EXPECT_EQ(turned.generation.eta_measured, upright.generation.eta_measured);
}

TEST(SampleGenerator, SameParametersGiveBitIdenticalSamples) {
  GeneratorParameters p;
  p.n_reference = 100;
  p.eta = 4.0;
  p.theta_deg = 15.0;
  p.configuration = 3;
  const Sample a = generate_sample(p);
  const Sample b = generate_sample(p);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t v = 0; v < a.vertices.size(); ++v) {
    EXPECT_EQ(a.vertices[v].x, b.vertices[v].x);  // exact: bit for bit
    EXPECT_EQ(a.vertices[v].y, b.vertices[v].y);
  }
  EXPECT_EQ(a.cells, b.cells);
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    EXPECT_EQ(a.bonds[k].cell_i, b.bonds[k].cell_i);
    EXPECT_EQ(a.bonds[k].cell_j, b.bonds[k].cell_j);
    EXPECT_EQ(a.bonds[k].v0, b.bonds[k].v0);
    EXPECT_EQ(a.bonds[k].v1, b.bonds[k].v1);
    EXPECT_EQ(a.bonds[k].length, b.bonds[k].length);
    EXPECT_EQ(a.bonds[k].normal.x, b.bonds[k].normal.x);
    EXPECT_EQ(a.bonds[k].normal.y, b.bonds[k].normal.y);
  }
  EXPECT_EQ(a.generation.stretch, b.generation.stretch);
  EXPECT_EQ(a.generation.eta_measured, b.generation.eta_measured);
  // Another configuration is another sample.
  p.configuration = 4;
  const Sample c = generate_sample(p);
  EXPECT_TRUE(c.vertices.size() != a.vertices.size() || c.vertices[0].x != a.vertices[0].x);
}

TEST(SampleGenerator, MaterialAndLoadingAreCopied) {
  GeneratorParameters p;
  p.n_reference = 16;
  p.material.cn = 3e6;
  p.material.law = "mohr-brittle";
  p.loading.time_step = 2e-8;
  p.diameter = 0.1;
  const Sample s = generate_sample(p);
  EXPECT_EQ(s.material.cn, 3e6);
  EXPECT_EQ(s.material.law, "mohr-brittle");
  EXPECT_EQ(s.loading.time_step, 2e-8);
  EXPECT_EQ(s.diameter, 0.1);
  EXPECT_EQ(s.cells.size(), 16u);
}

TEST(SampleGenerator, OutOfRangeParametersThrowInputError) {
  const auto fails = [](auto change) {
    GeneratorParameters p;
    p.n_reference = 16;
    change(p);
    EXPECT_THROW(generate_sample(p), InputError);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fails([](GeneratorParameters& p) { p.eta = 0.99; });
  fails([](GeneratorParameters& p) { p.eta = 10.5; });
  fails([nan](GeneratorParameters& p) { p.eta = nan; });
  fails([](GeneratorParameters& p) { p.n_reference = 3; });
  fails([](GeneratorParameters& p) { p.diameter = 0.0; });
  fails([](GeneratorParameters& p) { p.diameter = -0.05; });
  fails([nan](GeneratorParameters& p) { p.diameter = nan; });
  fails([](GeneratorParameters& p) { p.boundary_segments = 7; });
  fails([](GeneratorParameters& p) { p.lloyd_iterations = -1; });
  fails([](GeneratorParameters& p) { p.configuration = -1; });
  fails([nan](GeneratorParameters& p) { p.theta_deg = nan; });
  fails([](GeneratorParameters& p) { p.material.cn = -1.0; });
  // The edges of the ranges are accepted.
  GeneratorParameters p;
  p.n_reference = 4;
  p.eta = 10.0;
  p.boundary_segments = 8;
  p.lloyd_iterations = 0;
  EXPECT_NO_THROW(generate_sample(p));
}

}  // namespace
}  // namespace cellbreak::meshes
