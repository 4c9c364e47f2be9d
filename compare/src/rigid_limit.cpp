#include "cellbreak/compare/rigid_limit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace cellbreak::compare {

namespace {

struct Point {
  double young_over_cn;
  double x;  // Cn / E
  double r;
};

// r(0) of the straight line through a and b.
double richardson(const Point& a, const Point& b) {
  return (b.x * a.r - a.x * b.r) / (b.x - a.x);
}

// (x3^p - x2^p) / (x2^p - x1^p): increasing in p > 0 for x1 < x2 < x3.
double difference_ratio(const Point& p1, const Point& p2, const Point& p3, double p) {
  return (std::pow(p3.x, p) - std::pow(p2.x, p)) / (std::pow(p2.x, p) - std::pow(p1.x, p));
}

// p with (r3 - r2)/(r2 - r1) = difference_ratio(p), by bisection on [1e-3, 20]; NaN when
// the differences change sign (no monotone approach) or no p in the bracket fits.
double observed_order(const Point& p1, const Point& p2, const Point& p3) {
  const double d12 = p2.r - p1.r, d23 = p3.r - p2.r;
  if (!(d12 != 0) || !(d23 != 0) || (d12 > 0) != (d23 > 0)) return std::nan("");
  const double target = d23 / d12;
  double lo = 1e-3, hi = 20.0;
  if (target < difference_ratio(p1, p2, p3, lo) || target > difference_ratio(p1, p2, p3, hi)) {
    return std::nan("");
  }
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (difference_ratio(p1, p2, p3, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

RigidLimit extrapolate_to_rigid(const std::vector<RatioSample>& samples) {
  // Keyed by E/Cn, largest first: the stiffest (smallest x) first.
  std::map<double, std::vector<double>, std::greater<>> by_young;
  for (const RatioSample& s : samples) {
    if (std::isfinite(s.ratio) && std::isfinite(s.young_over_cn) && s.young_over_cn > 0) {
      by_young[s.young_over_cn].push_back(s.ratio);
    }
  }
  std::vector<Point> points;
  for (const auto& [young, ratios] : by_young) {
    double sum = 0;
    for (double r : ratios) sum += r;
    points.push_back({young, 1.0 / young, sum / static_cast<double>(ratios.size())});
  }
  RigidLimit out;
  out.points = static_cast<int>(points.size());
  if (points.empty()) return out;
  out.stiffest_young_over_cn = points[0].young_over_cn;
  out.stiffest_ratio = points[0].r;
  if (points.size() < 2) return out;
  out.limit = richardson(points[0], points[1]);
  out.slope = (points[1].r - points[0].r) / (points[1].x - points[0].x);
  if (points.size() < 3) return out;
  out.next_pair_limit = richardson(points[1], points[2]);
  out.uncertainty = std::abs(out.limit - out.next_pair_limit);
  out.observed_order = observed_order(points[0], points[1], points[2]);
  return out;
}

}  // namespace cellbreak::compare
