// Polygon geometry against closed forms: area, centroid and second moment of squares,
// rectangles and triangles; L and h of a rectangle are its sides (exact by construction of
// the 12 lambda / A definition); convexity and orientation predicates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes {
namespace {

// Round-off tolerance: a few ulps of the quantities below.
constexpr double kTight = 1e-14;

std::vector<Vec2> rectangle(Vec2 centre, double a, double b, double angle = 0.0) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  std::vector<Vec2> corners = {{-a / 2, -b / 2}, {a / 2, -b / 2}, {a / 2, b / 2}, {-a / 2, b / 2}};
  for (Vec2& p : corners) p = centre + Vec2{c * p.x - s * p.y, s * p.x + c * p.y};
  return corners;
}

TEST(Geometry, NormIsEuclidean) {
  EXPECT_DOUBLE_EQ(norm({3.0, 4.0}), 5.0);
  EXPECT_DOUBLE_EQ(norm({0.0, 0.0}), 0.0);
}

TEST(Geometry, UnitSquareClosedForms) {
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(signed_area(square), 1.0, kTight);
  const Vec2 c = centroid(square);
  EXPECT_NEAR(c.x, 0.5, kTight);
  EXPECT_NEAR(c.y, 0.5, kTight);
  const SecondMoment j = second_moment(square);  // int (x - 1/2)^2 over the square = 1/12
  EXPECT_NEAR(j.jxx, 1.0 / 12.0, kTight);
  EXPECT_NEAR(j.jyy, 1.0 / 12.0, kTight);
  EXPECT_NEAR(j.jxy, 0.0, kTight);
  const CellShape shape = cell_shape(square);
  EXPECT_NEAR(shape.long_size, 1.0, kTight);
  EXPECT_NEAR(shape.short_size, 1.0, kTight);
}

TEST(Geometry, ClockwiseSquareHasNegativeArea) {
  const std::vector<Vec2> square = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_NEAR(signed_area(square), -1.0, kTight);
  EXPECT_FALSE(is_strictly_convex_ccw(square));
}

TEST(Geometry, OffsetRectangleClosedForms) {
  // a x b rectangle centred at (3, -2): A = ab, J = diag(b a^3 / 12, a b^3 / 12).
  const double a = 4.0;
  const double b = 1.0;
  const std::vector<Vec2> r = rectangle({3.0, -2.0}, a, b);
  EXPECT_NEAR(signed_area(r), a * b, kTight);
  const Vec2 c = centroid(r);
  EXPECT_NEAR(c.x, 3.0, kTight);
  EXPECT_NEAR(c.y, -2.0, kTight);
  const SecondMoment j = second_moment(r);
  EXPECT_NEAR(j.jxx, b * a * a * a / 12.0, 1e-13);
  EXPECT_NEAR(j.jyy, a * b * b * b / 12.0, 1e-13);
  EXPECT_NEAR(j.jxy, 0.0, 1e-13);
  const CellShape shape = cell_shape(r);
  EXPECT_NEAR(shape.area, a * b, kTight);
  EXPECT_NEAR(shape.long_size, a, 1e-13);   // L = sqrt(12 lambda1 / A) = a exactly
  EXPECT_NEAR(shape.short_size, b, 1e-13);  // h = b
  EXPECT_NEAR(shape.long_axis_angle, 0.0, 1e-13);
}

TEST(Geometry, RotatedRectangleKeepsSizesAndGivesItsAxis) {
  const double angle = std::numbers::pi / 6.0;  // 30 degrees
  const CellShape shape = cell_shape(rectangle({0.01, 0.02}, 0.006, 0.001, angle));
  EXPECT_NEAR(shape.area, 6e-6, 1e-18);
  EXPECT_NEAR(shape.long_size / 0.006, 1.0, 1e-12);
  EXPECT_NEAR(shape.short_size / 0.001, 1.0, 1e-12);
  EXPECT_NEAR(shape.long_axis_angle, angle, 1e-12);
  // A rectangle long in y has its long axis at +90 degrees, inside (-pi/2, pi/2].
  const CellShape vertical = cell_shape(rectangle({0.0, 0.0}, 1.0, 3.0));
  EXPECT_NEAR(vertical.long_axis_angle, std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(vertical.long_size, 3.0, 1e-13);
}

TEST(Geometry, RightTriangleClosedForms) {
  // Legs a (x) and b (y): A = ab/2, centroid (a/3, b/3),
  // J = [a^3 b / 36, -a^2 b^2 / 72; ., a b^3 / 36].
  const double a = 3.0;
  const double b = 2.0;
  const std::vector<Vec2> t = {{1.0, 1.0}, {1.0 + a, 1.0}, {1.0, 1.0 + b}};
  EXPECT_NEAR(signed_area(t), a * b / 2.0, kTight);
  const Vec2 c = centroid(t);
  EXPECT_NEAR(c.x, 1.0 + a / 3.0, kTight);
  EXPECT_NEAR(c.y, 1.0 + b / 3.0, kTight);
  const SecondMoment j = second_moment(t);
  EXPECT_NEAR(j.jxx, a * a * a * b / 36.0, 1e-13);
  EXPECT_NEAR(j.jyy, a * b * b * b / 36.0, 1e-13);
  EXPECT_NEAR(j.jxy, -a * a * b * b / 72.0, 1e-13);
}

TEST(Geometry, StrictConvexity) {
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(is_strictly_convex_ccw(square));
  // A vertex in the middle of a side is not a strict corner.
  const std::vector<Vec2> collinear = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(is_strictly_convex_ccw(collinear));
  // A reflex corner.
  const std::vector<Vec2> arrow = {{0, 0}, {1, 0.5}, {2, 0}, {1, 2}};
  EXPECT_FALSE(is_strictly_convex_ccw(arrow));
  // A pentagram turns left at every corner but winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * (2 * k) / 5.0;
    star.push_back({std::cos(a), std::sin(a)});
  }
  EXPECT_FALSE(is_strictly_convex_ccw(star));
  // A repeated vertex (zero-length edge) is not strictly convex.
  const std::vector<Vec2> repeated = {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(is_strictly_convex_ccw(repeated));
  EXPECT_FALSE(is_strictly_convex_ccw(std::vector<Vec2>{{0, 0}, {1, 0}}));
}

TEST(Geometry, CellPolygonFollowsTheCellsVertexIndices) {
  Sample s;
  s.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  s.cells = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<Vec2> p = cell_polygon(s, 1);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1].x, 1.0);
  EXPECT_EQ(p[1].y, 1.0);
  EXPECT_EQ(p[2].x, 0.0);
  EXPECT_EQ(p[2].y, 1.0);
  EXPECT_THROW(cell_polygon(s, 2), std::out_of_range);
}

}  // namespace
}  // namespace cellbreak::meshes
