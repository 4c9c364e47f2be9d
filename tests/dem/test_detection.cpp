// Narrow phase: vertex-edge gives one point, edge-edge two, vertex-vertex none; pairs
// holding a live bond are never re-detected.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cellbreak::dem
