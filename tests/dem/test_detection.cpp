// Narrow phase: vertex-edge gives one point, edge-edge two, vertex-vertex none; pairs
// holding a live bond are never re-detected; the broad phase offers exactly the pairs whose
// grown boxes overlap, in (i, j) order, whatever the cells' sizes and spread; storage reused
// from an earlier call changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "cellbreak/dem/detection.hpp"

namespace cellbreak::dem {
namespace {

using meshes::Vec2;

std::vector<Vec2> square(double x, double y, double s) {
  return {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}};
}

TEST(NarrowPhase, EdgeEdgeGivesTwoPoints) {
  const auto a = square(0, 0, 1), b = square(0.25, 1.001, 1);
  std::vector<ContactPoint> out;
  collide_polygons(a, 0, b, 1, 0.01, 1e-2, out);
  ASSERT_EQ(out.size(), 2u);
  for (const ContactPoint& c : out) {
    EXPECT_NEAR(c.gap, 0.001, 1e-12);
    EXPECT_NEAR(c.normal.y * (c.a == 0 ? 1 : -1), 1.0, 1e-12);
  }
  EXPECT_NEAR(std::abs(out[0].point.x - out[1].point.x), 0.75, 1e-12);
}

TEST(NarrowPhase, VertexEdgeGivesOnePoint) {
  // a diamond standing on its corner 0.002 above the top edge of the unit square
  const std::vector<Vec2> diamond = {{0.5, 1.002}, {1.0, 1.502}, {0.5, 2.002}, {0.0, 1.502}};
  std::vector<ContactPoint> out;
  collide_polygons(square(0, 0, 1), 0, diamond, 1, 0.01, 1e-2, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].gap, 0.002, 1e-12);
  EXPECT_NEAR(out[0].point.x, 0.5, 1e-12);
}

TEST(NarrowPhase, VertexVertexIsDiscarded) {
  // a diamond whose corner faces the square's corner
  const double c = 1.0 + 0.002;
  const std::vector<Vec2> diamond = {
      {c, c}, {c + 0.5, c - 0.2}, {c + 0.7, c + 0.5}, {c - 0.2, c + 0.5}};
  std::vector<ContactPoint> out;
  collide_polygons(square(0, 0, 1), 0, diamond, 1, 0.01, 1e-2, out);
  EXPECT_TRUE(out.empty());
}

// Polygons in one flat list, as the simulation hands them to detection, with the platens
// under and above all of them.
struct Cells {
  std::vector<Vec2> v;
  std::vector<int> begin{0};
  void add(const std::vector<Vec2>& cell) {
    v.insert(v.end(), cell.begin(), cell.end());
    begin.push_back(static_cast<int>(v.size()));
  }
  DetectionInput input() const {
    DetectionInput in;
    in.vertices = v;
    in.vertex_begin = begin;
    in.n_cells = static_cast<int>(begin.size()) - 1;
    in.bottom_body = in.n_cells;
    in.top_body = in.n_cells + 1;
    in.bottom_y = -0.25;
    in.top_y = 0.0;
    for (const Vec2& p : v) in.top_y = std::max(in.top_y, p.y);
    in.alert = 0.05;
    return in;
  }
};

// Squares on a jittered n x n lattice, touching or near.
Cells jittered_lattice(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  Cells l;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) l.add(square(i + jitter(random), j + jitter(random), 0.98));
  }
  return l;
}

TEST(Detection, BondedPairsAreSkippedAndPlatensFound) {
  std::vector<Vec2> v = square(0, 0, 1);
  const auto b = square(1, 0, 1);
  v.insert(v.end(), b.begin(), b.end());
  const std::vector<int> begin = {0, 4, 8};
  DetectionInput in;
  in.vertices = v;
  in.vertex_begin = begin;
  in.n_cells = 2;
  in.bottom_body = 2;
  in.top_body = 3;
  in.bottom_y = 0.0;
  in.top_y = 1.0;
  in.alert = 1e-3;
  std::vector<ContactPoint> out;
  detect_contacts(
      in, [](int, int) { return true; }, out);
  EXPECT_EQ(out.size(), 8u);  // two vertices of each square on each platen
  detect_contacts(
      in, [](int, int) { return false; }, out);
  EXPECT_EQ(out.size(), 10u);  // and the shared edge, edge-edge
}

// Squares of random sizes on a jittered lattice (many touching or near), one fragment far
// away (the grid turns coarse) and one cell at NaN (it pairs with nothing): the pairs the
// broad phase hands to skip_pair are those of a test of every pair, in the same order.
TEST(Detection, BroadPhaseOffersExactlyTheOverlappingBoxes) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> size(0.5, 1.5), jitter(-0.3, 0.3);
  Cells cells;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j)
      cells.add(square(1.2 * i + jitter(random), 1.2 * j + jitter(random), size(random)));
  }
  cells.add(square(1e7, -3e6, 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cells.add({{nan, nan}, {nan, nan}, {nan, nan}});
  DetectionInput in = cells.input();
  in.bottom_platen = in.top_platen = false;
  const std::vector<Vec2>& v = cells.v;
  const std::vector<int>& begin = cells.begin;
  std::vector<std::pair<int, int>> offered;
  std::vector<ContactPoint> out;
  detect_contacts(
      in,
      [&](int i, int j) {
        offered.emplace_back(i, j);
        return true;
      },
      out);
  EXPECT_TRUE(out.empty());
  std::vector<std::pair<int, int>> expected;
  const auto box = [&](int c, int axis, bool upper) {
    double e =
        upper ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    for (int k = begin[c]; k < begin[c + 1]; ++k) {
      const double x = axis == 0 ? v[k].x : v[k].y;
      e = upper ? std::max(e, x) : std::min(e, x);
    }
    return e + (upper ? 0.5 : -0.5) * in.alert;
  };
  for (int i = 0; i < in.n_cells - 1; ++i) {  // the NaN cell (last) pairs with nothing
    for (int j = i + 1; j < in.n_cells - 1; ++j) {
      bool overlap = true;
      for (int axis = 0; axis < 2; ++axis) {
        overlap = overlap && !(box(j, axis, false) > box(i, axis, true) ||
                               box(i, axis, false) > box(j, axis, true));
      }
      if (overlap) expected.emplace_back(i, j);
    }
  }
  ASSERT_GT(expected.size(), 400u);
  EXPECT_EQ(offered, expected);
}

// The simulation hands detect_contacts the same storage at every step: a large disk, then a
// small one, then the large one again (the grid, the boxes and the pair lists all shrink and
// grow), must give exactly what calls with fresh storage give.
TEST(Detection, ReusedStorageGivesWhatFreshStorageGives) {
  const Cells large = jittered_lattice(16, 3), small = jittered_lattice(5, 4);
  const auto skip = [](int i, int j) { return (i + j) % 3 == 0; };  // some pairs bonded
  const auto same = [](const std::vector<ContactPoint>& p, const std::vector<ContactPoint>& q) {
    if (p.size() != q.size()) return false;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (p[k].a != q[k].a || p[k].b != q[k].b || p[k].feature_a != q[k].feature_a ||
          p[k].feature_b != q[k].feature_b || p[k].point.x != q[k].point.x ||
          p[k].point.y != q[k].point.y || p[k].normal.x != q[k].normal.x ||
          p[k].normal.y != q[k].normal.y || p[k].gap != q[k].gap) {
        return false;
      }
    }
    return true;
  };
  std::vector<ContactPoint> fresh_large, fresh_small, reused;
  detect_contacts(large.input(), skip, fresh_large);
  detect_contacts(small.input(), skip, fresh_small);
  ASSERT_GT(fresh_large.size(), 500u);  // cell pairs and platen vertices
  ASSERT_GT(fresh_small.size(), 40u);
  DetectionScratch scratch;
  for (const Cells* l : {&large, &small, &large, &small}) {
    detect_contacts(l->input(), skip, reused, &scratch);
    EXPECT_TRUE(same(reused, l == &large ? fresh_large : fresh_small));
  }
}

}  // namespace
}  // namespace cellbreak::dem
