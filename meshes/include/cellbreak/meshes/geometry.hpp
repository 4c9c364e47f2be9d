// Plane polygon geometry shared by the generator, the DEM and the analysis: signed area,
// centroid, second moments of area, convexity, and the long/short sizes of a cell used
// by the eta definition (docs/meshes.md, Generation 3). Free functions on point lists; all
// in double precision so that shared vertices stay bit-identical.
#pragma once

#include <span>
#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
double norm(Vec2 a);

// Signed area (positive when counter-clockwise).
double signed_area(std::span<const Vec2> polygon);
Vec2 centroid(std::span<const Vec2> polygon);

// Second moment of area about the centroid: {Ixx = int (y-yc)^2, Iyy = int (x-xc)^2,
// Ixy = int (x-xc)(y-yc)} of the region; tensor J = [[int dx^2, int dx dy],[., int dy^2]].
struct SecondMoment {
  double jxx = 0.0;  // int (x - xc)^2 dA
  double jyy = 0.0;  // int (y - yc)^2 dA
  double jxy = 0.0;  // int (x - xc)(y - yc) dA
};
SecondMoment second_moment(std::span<const Vec2> polygon);

// Long and short sizes L = sqrt(12 l1 / A), h = sqrt(12 l2 / A) from the eigenvalues
// l1 >= l2 of J (exact for a rectangle), and the direction of the long axis in radians,
// in (-pi/2, pi/2].
struct CellShape {
  double area = 0.0;
  double long_size = 0.0;
  double short_size = 0.0;
  double long_axis_angle = 0.0;
};
CellShape cell_shape(std::span<const Vec2> polygon);

// True when every corner turns left by more than `tolerance` (relative to the edge
// lengths): strictly convex and counter-clockwise.
bool is_strictly_convex_ccw(std::span<const Vec2> polygon, double tolerance = 1e-12);

// The vertices of cell c of a sample, in order.
std::vector<Vec2> cell_polygon(const Sample& sample, int c);

}  // namespace cellbreak::meshes
