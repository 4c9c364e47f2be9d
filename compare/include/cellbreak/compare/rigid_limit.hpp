// The FEM/DEM strength ratio extrapolated to rigid cells (E/Cn -> infinity) from the FEM's
// E/Cn sweep. The FEM's departure from the rigid-plastic problem the DEM solves is a smooth
// function of the compliance ratio x = Cn/E, so r(x) = r_inf + a x to first order: the limit
// is the first-order Richardson extrapolation through the two stiffest points. With a third
// point, the same extrapolation through the next pair checks the first-order assumption and
// their difference is the uncertainty (docs/compare.md, "The headline verdict").
#pragma once

#include <limits>
#include <vector>

namespace cellbreak::compare {

// One FEM E/Cn value with a finite FEM/DEM ratio.
struct RatioSample {
  double young_over_cn = 0;  // > 0
  double ratio = 0;          // mean FEM / mean DEM sigma_yy, finite
};

struct RigidLimit {
  int points = 0;  // finite samples used (every sample given)
  double limit = std::numeric_limits<double>::quiet_NaN();  // r_inf, two stiffest points
  double slope = std::numeric_limits<double>::quiet_NaN();  // a of r = r_inf + a Cn/E
  // r_inf through the second and third stiffest points (three or more points).
  double next_pair_limit = std::numeric_limits<double>::quiet_NaN();
  // |limit - next_pair_limit|: 0 for an exactly first-order departure; bounds the error of
  // the limit when the departure goes as x^p with (x3/x2)^p >= 2.
  double uncertainty = std::numeric_limits<double>::quiet_NaN();
  // p of r = r_inf + c x^p through the three stiffest points, when the two successive
  // differences have the same sign (NaN otherwise); 1 for a first-order departure.
  double observed_order = std::numeric_limits<double>::quiet_NaN();
  // The stiffest point (the largest E/Cn), what is left to judge without a limit.
  double stiffest_young_over_cn = std::numeric_limits<double>::quiet_NaN();
  double stiffest_ratio = std::numeric_limits<double>::quiet_NaN();
  bool has_limit() const { return points >= 2; }
  bool has_uncertainty() const { return points >= 3; }
};

// Samples in any order; non-finite ratios and E/Cn <= 0 are left out; equal E/Cn values
// are averaged (they are the same FEM problem).
RigidLimit extrapolate_to_rigid(const std::vector<RatioSample>& samples);

}  // namespace cellbreak::compare
