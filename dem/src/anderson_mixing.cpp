#include "cellbreak/dem/anderson_mixing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cellbreak::dem {

namespace {

double dot(const double* a, const double* b, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

AndersonMixer::AndersonMixer(int depth, std::size_t size)
    : depth_(depth),
      size_(size),
      previous_f_(size),
      previous_g_(size),
      df_(static_cast<std::size_t>(depth) * size),
      dg_(static_cast<std::size_t>(depth) * size),
      gram_(static_cast<std::size_t>(depth) * depth),
      f_(size),
      a_(static_cast<std::size_t>(depth) * depth),
      b_(depth),
      c_(depth) {
  if (depth < 1 || depth > 16) throw std::invalid_argument("Anderson depth must be in [1, 16]");
}

void AndersonMixer::reset() {
  count_ = 0;
  next_ = 0;
  have_previous_ = false;
}

bool AndersonMixer::mix(std::span<const double> x, std::span<double> g) {
  const std::size_t n = size_;
  for (std::size_t i = 0; i < n; ++i) f_[i] = g[i] - x[i];
  if (have_previous_) {
    double* df = &df_[static_cast<std::size_t>(next_) * n];
    double* dg = &dg_[static_cast<std::size_t>(next_) * n];
    for (std::size_t i = 0; i < n; ++i) {
      df[i] = f_[i] - previous_f_[i];
      dg[i] = g[i] - previous_g_[i];
    }
    count_ = std::min(count_ + 1, depth_);
    for (int j = 0; j < count_; ++j) {
      const double v = dot(df, &df_[static_cast<std::size_t>(j) * n], n);
      gram_[static_cast<std::size_t>(next_) * depth_ + j] = v;
      gram_[static_cast<std::size_t>(j) * depth_ + next_] = v;
    }
    next_ = (next_ + 1) % depth_;
  }
  std::copy(f_.begin(), f_.end(), previous_f_.begin());
  std::copy(g.begin(), g.end(), previous_g_.begin());
  have_previous_ = true;
  if (count_ == 0) return false;

  // Normal equations (dF^T dF) gamma = dF^T f, Gaussian elimination with partial pivoting.
  const int m = count_;
  double largest = 0.0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) a_[i * m + j] = gram_[static_cast<std::size_t>(i) * depth_ + j];
    b_[i] = dot(&df_[static_cast<std::size_t>(i) * n], f_.data(), n);
    largest = std::max(largest, a_[i * m + i]);
  }
  if (!(largest > 0.0) || !std::isfinite(largest)) return false;
  for (int i = 0; i < m; ++i) a_[i * m + i] += 1e-12 * largest;  // round-off, not physics
  for (int col = 0; col < m; ++col) {
    int pivot = col;
    for (int i = col + 1; i < m; ++i) {
      if (std::abs(a_[i * m + col]) > std::abs(a_[pivot * m + col])) pivot = i;
    }
    if (std::abs(a_[pivot * m + col]) <= 1e-14 * largest) return false;
    if (pivot != col) {
      for (int j = 0; j < m; ++j) std::swap(a_[col * m + j], a_[pivot * m + j]);
      std::swap(b_[col], b_[pivot]);
    }
    for (int i = col + 1; i < m; ++i) {
      const double factor = a_[i * m + col] / a_[col * m + col];
      for (int j = col; j < m; ++j) a_[i * m + j] -= factor * a_[col * m + j];
      b_[i] -= factor * b_[col];
    }
  }
  for (int i = m - 1; i >= 0; --i) {
    double s = b_[i];
    for (int j = i + 1; j < m; ++j) s -= a_[i * m + j] * c_[j];
    c_[i] = s / a_[i * m + i];
  }
  for (int j = 0; j < m; ++j) {
    if (!std::isfinite(c_[j])) return false;
  }
  for (int j = 0; j < m; ++j) {
    const double* dg = &dg_[static_cast<std::size_t>(j) * n];
    const double gamma = c_[j];
    for (std::size_t i = 0; i < n; ++i) g[i] -= gamma * dg[i];
  }
  return true;
}

}  // namespace cellbreak::dem
