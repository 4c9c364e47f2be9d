#include "cellbreak/dem/anderson_mixing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cellbreak::dem {

AndersonMixer::AndersonMixer(int depth, std::size_t size, int chunks) {
  reshape(depth, size, chunks);
}

void AndersonMixer::reshape(int depth, std::size_t size, int chunks) {
  if (depth < 1 || depth > 16) throw std::invalid_argument("Anderson depth must be in [1, 16]");
  if (chunks < 1) throw std::invalid_argument("Anderson mixing needs at least one chunk");
  depth_ = depth;
  size_ = size;
  // Every entry is written before it is read (the history is used up to count_ columns), so
  // resizing without clearing keeps the arithmetic of a fresh mixer.
  previous_f_.resize(size);
  previous_g_.resize(size);
  df_.resize(static_cast<std::size_t>(depth) * size);
  dg_.resize(static_cast<std::size_t>(depth) * size);
  gram_.resize(static_cast<std::size_t>(depth) * depth);
  partial_.resize(static_cast<std::size_t>(chunks));
  a_.resize(static_cast<std::size_t>(depth) * depth);
  b_.resize(depth);
  c_.resize(depth);
  used_ = 0;
  reset();
}

void AndersonMixer::reset() {
  count_ = 0;
  next_ = 0;
  have_previous_ = false;
}

bool AndersonMixer::mix(std::span<const double> x, std::span<double> g) {
  if (partial_.size() != 1) throw std::logic_error("AndersonMixer::mix needs a one-chunk mixer");
  accumulate(0, 0, size_, x, g);
  if (!solve()) return false;
  correct(0, size_, g);
  return true;
}

namespace {

// The fused pass of accumulate() for M columns, M a constant so that the accumulators stay in
// registers. Each accumulator adds its terms in index order.
template <int M>
void accumulate_fixed(std::size_t n, std::size_t begin, std::size_t end, const double* x,
                      const double* g, double* previous_f, double* previous_g, double* df,
                      double* df_new, double* dg_new, double* gram, double* b) {
  double gs[M] = {}, bs[M] = {};
  for (std::size_t i = begin; i < end; ++i) {
    const double f = g[i] - x[i];
    const double d = f - previous_f[i];
    df_new[i] = d;
    dg_new[i] = g[i] - previous_g[i];
    previous_f[i] = f;
    previous_g[i] = g[i];
    for (int j = 0; j < M; ++j) {
      const double dj = df[static_cast<std::size_t>(j) * n + i];
      gs[j] += d * dj;
      bs[j] += dj * f;
    }
  }
  for (int j = 0; j < M; ++j) {
    gram[j] = gs[j];
    b[j] = bs[j];
  }
}

template <int... M>
void accumulate_any(int m, std::integer_sequence<int, M...>, std::size_t n, std::size_t begin,
                    std::size_t end, const double* x, const double* g, double* previous_f,
                    double* previous_g, double* df, double* df_new, double* dg_new, double* gram,
                    double* b) {
  ((m == M + 1 ? accumulate_fixed<M + 1>(n, begin, end, x, g, previous_f, previous_g, df, df_new,
                                         dg_new, gram, b)
               : void()),
   ...);
}

// g[i] -= sum_j c_j dg_j[i] for M columns, in column order.
template <int M>
void correct_fixed(std::size_t n, std::size_t begin, std::size_t end, const double* c,
                   const double* dg, double* g) {
  for (std::size_t i = begin; i < end; ++i) {
    double v = g[i];
    for (int j = 0; j < M; ++j) v -= c[j] * dg[static_cast<std::size_t>(j) * n + i];
    g[i] = v;
  }
}

template <int... M>
void correct_any(int m, std::integer_sequence<int, M...>, std::size_t n, std::size_t begin,
                 std::size_t end, const double* c, const double* dg, double* g) {
  ((m == M + 1 ? correct_fixed<M + 1>(n, begin, end, c, dg, g) : void()), ...);
}

}  // namespace

void AndersonMixer::accumulate_columns(int m, std::size_t begin, std::size_t end,
                                       std::span<const double> x, std::span<const double> g,
                                       double* gram, double* b) {
  const std::size_t n = size_;
  accumulate_any(m, std::make_integer_sequence<int, 16>(), n, begin, end, x.data(), g.data(),
                 previous_f_.data(), previous_g_.data(), df_.data(),
                 &df_[static_cast<std::size_t>(next_) * n],
                 &dg_[static_cast<std::size_t>(next_) * n], gram, b);
}

void AndersonMixer::accumulate(int chunk, std::size_t begin, std::size_t end,
                               std::span<const double> x, std::span<const double> g) {
  // The columns the coming solve() uses: the stored ones and the new one (none the first time).
  const int m = have_previous_ ? std::min(count_ + 1, depth_) : 0;
  double gram[16] = {};
  double b[16] = {};
  if (!have_previous_) {
    for (std::size_t i = begin; i < end; ++i) {
      previous_f_[i] = g[i] - x[i];
      previous_g_[i] = g[i];
    }
  } else {
    accumulate_columns(m, begin, end, x, g, gram, b);
  }
  Partial& p = partial_[static_cast<std::size_t>(chunk)];
  std::copy(gram, gram + 16, p.gram);
  std::copy(b, b + 16, p.b);
}

bool AndersonMixer::solve() {
  used_ = 0;
  if (!have_previous_) {
    have_previous_ = true;
    return false;
  }
  const int m = std::min(count_ + 1, depth_);
  auto sum = [this](double(Partial::*values)[16], int j) {  // chunk order, fixed
    double v = (partial_[0].*values)[j];
    for (std::size_t c = 1; c < partial_.size(); ++c) v += (partial_[c].*values)[j];
    return v;
  };
  for (int j = 0; j < m; ++j) {
    const double v = sum(&Partial::gram, j);
    gram_[static_cast<std::size_t>(next_) * depth_ + j] = v;
    gram_[static_cast<std::size_t>(j) * depth_ + next_] = v;
  }
  count_ = m;
  next_ = (next_ + 1) % depth_;

  // Normal equations (dF^T dF) gamma = dF^T f, Gaussian elimination with partial pivoting.
  double largest = 0.0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) a_[i * m + j] = gram_[static_cast<std::size_t>(i) * depth_ + j];
    b_[i] = sum(&Partial::b, i);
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
  used_ = m;
  return true;
}

void AndersonMixer::correct(std::size_t begin, std::size_t end, std::span<double> g) const {
  correct_any(used_, std::make_integer_sequence<int, 16>(), size_, begin, end, c_.data(),
              dg_.data(), g.data());
}

}  // namespace cellbreak::dem
