// The assembly grid: every local contribution (cell, interface pair, platen face; residual,
// dF/dlambda and tangent) is rounded to a multiple of a power of two, 2^-44 of its scale, so
// that sums of such numbers are exact in double precision and therefore independent of the
// order in which the ranks add them. The rounding is far below the Newton tolerance (see
// validate() in fem_parameters.cpp). Private to fem/src.
#pragma once

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace cellbreak::fem {

// The grid step for contributions of magnitude `scale`.
inline double grid_quantum(double scale) {
  return std::ldexp(1.0, std::ilogb(scale) - 44);
}
inline double on_grid(double value, double quantum) {
  return std::nearbyint(value / quantum) * quantum;
}
inline void round_to_grid(dealii::Vector<double>& v, double quantum) {
  for (auto& x : v) x = on_grid(x, quantum);
}
inline void round_to_grid(dealii::FullMatrix<double>& m, double quantum) {
  for (auto& x : m) x = on_grid(x, quantum);
}

}  // namespace cellbreak::fem
