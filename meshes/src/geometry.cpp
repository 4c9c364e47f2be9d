#include "cellbreak/meshes/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cellbreak::meshes {

namespace {

// Moments are taken about the first vertex: small coordinates, no cancellation
// against the absolute position of the cell in the disk.
struct RawMoments {
  double area = 0.0;
  double sx = 0.0;   // int x dA
  double sy = 0.0;   // int y dA
  double sxx = 0.0;  // int x^2 dA
  double syy = 0.0;  // int y^2 dA
  double sxy = 0.0;  // int x y dA
};

RawMoments raw_moments(std::span<const Vec2> polygon) {
  RawMoments m;
  const std::size_t n = polygon.size();
  if (n < 3) return m;
  const Vec2 origin = polygon[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = polygon[i] - origin;
    const Vec2 q = polygon[(i + 1) % n] - origin;
    const double c = cross(p, q);
    m.area += c;
    m.sx += c * (p.x + q.x);
    m.sy += c * (p.y + q.y);
    m.sxx += c * (p.x * p.x + p.x * q.x + q.x * q.x);
    m.syy += c * (p.y * p.y + p.y * q.y + q.y * q.y);
    m.sxy += c * (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y);
  }
  m.area /= 2.0;
  m.sx /= 6.0;
  m.sy /= 6.0;
  m.sxx /= 12.0;
  m.syy /= 12.0;
  m.sxy /= 24.0;
  return m;
}

}  // namespace

double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}

double signed_area(std::span<const Vec2> polygon) {
  return raw_moments(polygon).area;
}

Vec2 centroid(std::span<const Vec2> polygon) {
  if (polygon.empty()) return {};
  const RawMoments m = raw_moments(polygon);
  if (m.area == 0.0) {
    // Degenerate polygon: the vertex average is the only meaningful centre.
    Vec2 sum;
    for (const Vec2 p : polygon) sum = sum + p;
    return (1.0 / static_cast<double>(polygon.size())) * sum;
  }
  return polygon[0] + Vec2{m.sx / m.area, m.sy / m.area};
}

SecondMoment second_moment(std::span<const Vec2> polygon) {
  const RawMoments m = raw_moments(polygon);
  if (m.area == 0.0) return {};
  // Parallel-axis shift from the first vertex to the centroid.
  const double xc = m.sx / m.area;
  const double yc = m.sy / m.area;
  return {m.sxx - m.area * xc * xc, m.syy - m.area * yc * yc, m.sxy - m.area * xc * yc};
}

CellShape cell_shape(std::span<const Vec2> polygon) {
  CellShape shape;
  shape.area = signed_area(polygon);
  if (!(shape.area > 0.0)) return shape;
  const SecondMoment j = second_moment(polygon);
  const double mean = 0.5 * (j.jxx + j.jyy);
  const double radius = std::hypot(0.5 * (j.jxx - j.jyy), j.jxy);
  const double l1 = mean + radius;
  const double l2 = std::max(mean - radius, 0.0);
  shape.long_size = std::sqrt(12.0 * l1 / shape.area);
  shape.short_size = std::sqrt(12.0 * l2 / shape.area);
  double angle = 0.5 * std::atan2(2.0 * j.jxy, j.jxx - j.jyy);  // in (-pi/2, pi/2]
  if (angle <= -0.5 * std::numbers::pi) angle += std::numbers::pi;
  shape.long_axis_angle = angle;
  return shape;
}

bool is_strictly_convex_ccw(std::span<const Vec2> polygon, double tolerance) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon[i] - polygon[(i + n - 1) % n];
    const Vec2 e2 = polygon[(i + 1) % n] - polygon[i];
    const double c = cross(e1, e2);
    if (!(c > tolerance * norm(e1) * norm(e2))) return false;
    turning += std::atan2(c, dot(e1, e2));
  }
  // All left turns and one full turn: a polygon winding twice also turns left everywhere.
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

std::vector<Vec2> cell_polygon(const Sample& sample, int c) {
  if (c < 0 || c >= static_cast<int>(sample.cells.size())) {
    throw std::out_of_range("cell_polygon: cell " + std::to_string(c) + " does not exist");
  }
  const std::vector<int>& cell = sample.cells[static_cast<std::size_t>(c)];
  std::vector<Vec2> polygon;
  polygon.reserve(cell.size());
  for (const int v : cell) polygon.push_back(sample.vertices.at(static_cast<std::size_t>(v)));
  return polygon;
}

}  // namespace cellbreak::meshes
