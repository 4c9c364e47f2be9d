#include "cellbreak/compare/anisotropy_tensors.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace cellbreak::compare {

Eigen2 eigen_decomposition(const SymmetricTensor2& t) {
  const double mean = 0.5 * (t.xx + t.yy);
  const double half_diff = 0.5 * (t.xx - t.yy);
  const double radius = std::hypot(half_diff, t.xy);
  double direction = 0.5 * std::atan2(2.0 * t.xy, t.xx - t.yy);
  if (direction < 0) direction += std::numbers::pi;
  return {mean + radius, mean - radius, direction};
}

SymmetricTensor2 fabric_tensor(const std::vector<Branch>& branches) {
  SymmetricTensor2 f;
  for (const auto& b : branches) {
    const double c = std::cos(b.theta), s = std::sin(b.theta);
    f.xx += c * c;
    f.xy += c * s;
    f.yy += s * s;
  }
  const double n = static_cast<double>(branches.size());
  if (n > 0) {
    f.xx /= n;
    f.xy /= n;
    f.yy /= n;
  }
  return f;
}

namespace {

// Values of a binned conditional mean with empty bins filled by periodic linear
// interpolation between the nearest non-empty bins (all NaN when every bin is empty).
// Two sweeps find each bin's nearest non-empty neighbours, so the cost is linear.
std::vector<double> filled(const AngularDistribution& d, double AngularBin::*member) {
  const int n = static_cast<int>(d.bins.size());
  std::vector<double> v(n);
  int last_full = -1;
  for (int k = 0; k < n; ++k) {
    v[k] = d.bins[k].*member;
    if (d.bins[k].count > 0) last_full = k;
  }
  if (last_full < 0) return v;
  // before[k]: distance back to the nearest non-empty bin (periodic); after[k]: forward.
  std::vector<int> before(n), after(n);
  int previous = last_full - n;
  for (int k = 0; k < n; ++k) {
    if (d.bins[k].count > 0) previous = k;
    before[k] = k - previous;
  }
  int first_full = 0;
  while (d.bins[first_full].count == 0) ++first_full;
  int next = first_full + n;
  for (int k = n - 1; k >= 0; --k) {
    if (d.bins[k].count > 0) next = k;
    after[k] = next - k;
  }
  for (int k = 0; k < n; ++k) {
    if (d.bins[k].count > 0) continue;
    const double vb = d.bins[(k - before[k] + n) % n].*member;
    const double va = d.bins[(k + after[k]) % n].*member;
    v[k] = vb + (va - vb) * before[k] / static_cast<double>(before[k] + after[k]);
  }
  return v;
}

Anisotropy normalised_anisotropy(const SymmetricTensor2& t, double trace_reference) {
  const Eigen2 e = eigen_decomposition(t);
  return {2.0 * (e.major - e.minor) / trace_reference, e.major_direction};
}

}  // namespace

BranchFrameAnisotropies branch_frame_anisotropies(const std::vector<Branch>& branches,
                                                  const AngularDistribution& d) {
  BranchFrameAnisotropies out;
  out.fabric = fabric_tensor(branches);
  {
    const Eigen2 e = eigen_decomposition(out.fabric);
    out.contacts = {2.0 * (e.major - e.minor), e.major_direction};
  }
  const std::vector<double> l = filled(d, &AngularBin::mean_length);
  const std::vector<double> fn = filled(d, &AngularBin::mean_f_n);
  const std::vector<double> ft = filled(d, &AngularBin::mean_f_t);
  const double weight = d.bin_width / std::numbers::pi;
  double tn_xy = 0, tn_yx = 0;
  for (std::size_t k = 0; k < d.bins.size(); ++k) {
    const double theta = 0.5 * (d.bins[k].theta_lo + d.bins[k].theta_hi);
    const double c = std::cos(theta), s = std::sin(theta);
    // n = (c, s), t = (-s, c)
    out.length_tensor.xx += weight * l[k] * c * c;
    out.length_tensor.xy += weight * l[k] * c * s;
    out.length_tensor.yy += weight * l[k] * s * s;
    out.normal_force_tensor.xx += weight * fn[k] * c * c;
    out.normal_force_tensor.xy += weight * fn[k] * c * s;
    out.normal_force_tensor.yy += weight * fn[k] * s * s;
    out.tangential_force_tensor.xx += weight * ft[k] * c * -s;
    tn_xy += weight * ft[k] * c * c;
    tn_yx += weight * ft[k] * s * -s;
    out.tangential_force_tensor.yy += weight * ft[k] * s * c;
  }
  out.tangential_force_tensor.xy = 0.5 * (tn_xy + tn_yx);
  out.mean_length = out.length_tensor.xx + out.length_tensor.yy;
  out.mean_f_n = out.normal_force_tensor.xx + out.normal_force_tensor.yy;
  out.length = normalised_anisotropy(out.length_tensor, out.mean_length);
  out.normal_force = normalised_anisotropy(out.normal_force_tensor, out.mean_f_n);
  out.tangential_force = normalised_anisotropy(out.tangential_force_tensor, out.mean_f_n);
  return out;
}

}  // namespace cellbreak::compare
