// The FEM quad mesh of a sample (docs/meshes.md, "FEM quad mesh"): n quads per n-gon,
// 4^refine children each, convex with positive Jacobian at every corner, areas preserved,
// quads tagged with their cell, no node shared by two cells, and the nodes on the two
// sides of every shared cell edge at bit-identical positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <vector>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/quad_mesh.hpp"
#include "generated_samples.hpp"

namespace cellbreak::meshes {
namespace {

using testing::generated_sample;

std::vector<Vec2> quad_polygon(const QuadMesh& mesh, std::size_t q) {
  std::vector<Vec2> p;
  for (int v : mesh.quads[q]) p.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
  return p;
}

void expect_counts_and_tags(const Sample& s, const QuadMesh& mesh, int refine) {
  std::size_t expected = 0;
  for (const auto& cell : s.cells) expected += cell.size() << (2 * refine);
  ASSERT_EQ(mesh.quads.size(), expected);
  ASSERT_EQ(mesh.quad_cell.size(), expected);
  // Quads come cell by cell, n * 4^refine per n-gon, tagged with that cell.
  std::size_t q = 0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const std::size_t count = s.cells[c].size() << (2 * refine);
    for (std::size_t k = 0; k < count; ++k, ++q) EXPECT_EQ(mesh.quad_cell[q], static_cast<int>(c));
  }
  // Per-cell copies: no node is used by quads of two cells.
  std::vector<int> owner(mesh.vertices.size(), -1);
  for (std::size_t k = 0; k < mesh.quads.size(); ++k) {
    for (int v : mesh.quads[k]) {
      int& o = owner[static_cast<std::size_t>(v)];
      if (o == -1) o = mesh.quad_cell[k];
      EXPECT_EQ(o, mesh.quad_cell[k]);
    }
  }
  EXPECT_TRUE(std::none_of(owner.begin(), owner.end(), [](int o) { return o == -1; }));
}

void expect_convex_quads(const QuadMesh& mesh) {
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const std::vector<Vec2> p = quad_polygon(mesh, q);
    for (int k = 0; k < 4; ++k) {
      // Jacobian of the bilinear map at corner k: cross of its two outgoing edges.
      const Vec2 corner = p[static_cast<std::size_t>(k)];
      const Vec2 next = p[static_cast<std::size_t>((k + 1) % 4)];
      const Vec2 previous = p[static_cast<std::size_t>((k + 3) % 4)];
      EXPECT_GT(cross(next - corner, previous - corner), 0.0) << "quad " << q << " corner " << k;
    }
    EXPECT_TRUE(is_strictly_convex_ccw(p)) << "quad " << q;
  }
}

void expect_area_per_cell(const Sample& s, const QuadMesh& mesh) {
  std::vector<double> area(s.cells.size(), 0.0);
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    area[static_cast<std::size_t>(mesh.quad_cell[q])] += signed_area(quad_polygon(mesh, q));
  }
  double total = 0.0;
  double expected_total = 0.0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const double expected = signed_area(cell_polygon(s, static_cast<int>(c)));
    EXPECT_NEAR(area[c] / expected, 1.0, 1e-12) << "cell " << c;
    total += area[c];
    expected_total += expected;
  }
  EXPECT_NEAR(total / expected_total, 1.0, 1e-12);
}

void expect_matching_nodes(const Sample& s, const QuadMesh& mesh, int refine) {
  // Nodes of each cell.
  std::vector<std::set<int>> cell_nodes(s.cells.size());
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    for (int v : mesh.quads[q]) cell_nodes[static_cast<std::size_t>(mesh.quad_cell[q])].insert(v);
  }
  // The nodes of a cell on segment a-b, as exact coordinates sorted by position along it.
  const auto nodes_on = [&](int cell, Vec2 a, Vec2 b) {
    std::vector<std::tuple<double, double, double>> on;
    const Vec2 d = b - a;
    const double l2 = dot(d, d);
    for (int v : cell_nodes[static_cast<std::size_t>(cell)]) {
      const Vec2 p = mesh.vertices[static_cast<std::size_t>(v)];
      const double t = dot(p - a, d) / l2;
      if (std::abs(cross(d, p - a)) <= 1e-9 * l2 && t > -1e-9 && t < 1.0 + 1e-9) {
        on.emplace_back(t, p.x, p.y);
      }
    }
    std::sort(on.begin(), on.end());
    return on;
  };
  const std::size_t per_edge = (std::size_t{1} << (refine + 1)) + 1;  // 3 or 5 nodes
  for (const Bond& b : s.bonds) {
    const Vec2 a = s.vertices[static_cast<std::size_t>(b.v0)];
    const Vec2 e = s.vertices[static_cast<std::size_t>(b.v1)];
    const auto side_i = nodes_on(b.cell_i, a, e);
    const auto side_j = nodes_on(b.cell_j, a, e);
    ASSERT_EQ(side_i.size(), per_edge);
    ASSERT_EQ(side_j.size(), per_edge);
    for (std::size_t k = 0; k < per_edge; ++k) {
      EXPECT_EQ(std::get<1>(side_i[k]), std::get<1>(side_j[k]));  // exact equality
      EXPECT_EQ(std::get<2>(side_i[k]), std::get<2>(side_j[k]));
    }
  }
}

class QuadMeshOfSample : public ::testing::TestWithParam<std::tuple<double, int>> {
 protected:
  const Sample& sample() const { return generated_sample(100, std::get<0>(GetParam())); }
  int refine() const { return std::get<1>(GetParam()); }
};

// ctest runs each test in its own process, which generates its sample again: the checks
// of one mesh are grouped in one test.
TEST_P(QuadMeshOfSample, ConvexTaggedAreaPreservingAndMatchedAcrossEdges) {
  const Sample& s = sample();
  const QuadMesh mesh = build_quad_mesh(s, refine());
  expect_counts_and_tags(s, mesh, refine());
  expect_convex_quads(mesh);
  expect_area_per_cell(s, mesh);
  expect_matching_nodes(s, mesh, refine());
}

INSTANTIATE_TEST_SUITE_P(EtaOneAndSix, QuadMeshOfSample,
                         ::testing::Combine(::testing::Values(1.0, 6.0), ::testing::Values(0, 1)));

TEST(QuadMesh, SquareCellGivesFourQuadsAroundItsCentroid) {
  Sample s;
  s.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  s.cells = {{0, 1, 2, 3}};
  const QuadMesh mesh = build_quad_mesh(s, 0);
  ASSERT_EQ(mesh.quads.size(), 4u);
  for (std::size_t q = 0; q < 4; ++q) {
    const std::vector<Vec2> p = quad_polygon(mesh, q);
    EXPECT_EQ(p[0].x, 1.0);  // centroid first
    EXPECT_EQ(p[0].y, 1.0);
    EXPECT_DOUBLE_EQ(signed_area(p), 1.0);  // each a unit square
  }
  EXPECT_THROW(build_quad_mesh(s, -1), InputError);
}

}  // namespace
}  // namespace cellbreak::meshes
