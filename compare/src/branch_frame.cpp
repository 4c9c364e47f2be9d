#include "cellbreak/compare/branch_frame.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

using meshes::Vec2;

Branch make_branch(Vec2 branch_vector, Vec2 force_on_j) {
  Branch b;
  b.branch = branch_vector;
  b.force_on_j = force_on_j;
  b.length = std::hypot(branch_vector.x, branch_vector.y);
  const Vec2 n{branch_vector.x / b.length, branch_vector.y / b.length};
  const Vec2 t{-n.y, n.x};
  // f_ij = f'_n n' - f'_t t'; compression pushes j away from i, i.e. along +n'.
  b.f_n = force_on_j.x * n.x + force_on_j.y * n.y;
  b.f_t = -(force_on_j.x * t.x + force_on_j.y * t.y);
  double theta = std::atan2(n.y, n.x);
  if (theta < 0) theta += std::numbers::pi;
  if (theta >= std::numbers::pi) theta -= std::numbers::pi;
  b.theta = theta;
  return b;
}

namespace {

std::vector<Branch> branches_where(const meshes::Result& result, bool include_broken) {
  std::vector<Branch> out;
  for (const auto& bond : result.bonds) {
    const bool cohesive = bond.state != meshes::BondStateKind::kBroken;
    const bool loaded = bond.force.x != 0.0 || bond.force.y != 0.0;
    if (!(cohesive || (include_broken && loaded))) continue;
    if (bond.branch.x == 0.0 && bond.branch.y == 0.0) continue;
    out.push_back(make_branch(bond.branch, bond.force));
  }
  return out;
}

}  // namespace

std::vector<Branch> cohesive_branches(const meshes::Result& result) {
  return branches_where(result, false);
}
std::vector<Branch> loaded_branches(const meshes::Result& result) {
  return branches_where(result, true);
}

void check_bin_width(const std::string& what, double bin_width_deg) {
  const double n_real = 180.0 / bin_width_deg;
  const bool finite = std::isfinite(bin_width_deg) && bin_width_deg > 0;
  if (!finite || n_real < kMinAngularBins - 1e-9 || n_real > kMaxAngularBins + 1e-9 ||
      std::abs(n_real - std::round(n_real)) > 1e-9) {
    throw InputError(fmt::format(
        "{}: {} deg gives {} bins over 180 deg (allowed: a whole number of {} to {} bins, "
        "i.e. a width of {} to {} deg dividing 180)",
        what, bin_width_deg, finite ? fmt::format("{:.6g}", n_real) : std::string("no"),
        kMinAngularBins, kMaxAngularBins, 180.0 / kMaxAngularBins, 180.0 / kMinAngularBins));
  }
}

AngularDistribution bin_branches(const std::vector<Branch>& branches, double bin_width_deg) {
  check_bin_width("bin width", bin_width_deg);
  const int n_bins = static_cast<int>(std::lround(180.0 / bin_width_deg));
  AngularDistribution d;
  d.bin_width = std::numbers::pi / n_bins;
  d.bins.resize(n_bins);
  std::vector<double> sum_l(n_bins, 0.0), sum_fn(n_bins, 0.0), sum_ft(n_bins, 0.0);
  for (const auto& b : branches) {
    int k = static_cast<int>(b.theta / d.bin_width);
    k = std::clamp(k, 0, n_bins - 1);
    ++d.bins[k].count;
    sum_l[k] += b.length;
    sum_fn[k] += b.f_n;
    sum_ft[k] += b.f_t;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double total = static_cast<double>(branches.size());
  for (int k = 0; k < n_bins; ++k) {
    auto& bin = d.bins[k];
    bin.theta_lo = k * d.bin_width;
    bin.theta_hi = (k + 1) * d.bin_width;
    // A branch direction is an axis: half the count at Theta', half at Theta' + pi.
    bin.p_c = total > 0 ? bin.count / (total * d.bin_width) / 2.0 : nan;
    bin.mean_length = bin.count > 0 ? sum_l[k] / bin.count : nan;
    bin.mean_f_n = bin.count > 0 ? sum_fn[k] / bin.count : nan;
    bin.mean_f_t = bin.count > 0 ? sum_ft[k] / bin.count : nan;
  }
  return d;
}

void write_angular_distribution_csv(const AngularDistribution& distribution,
                                    const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "theta_deg,count,p_c,mean_length,mean_f_n,mean_f_t\n";
    for (const auto& bin : distribution.bins) {
      const double centre = 0.5 * (bin.theta_lo + bin.theta_hi) * 180.0 / std::numbers::pi;
      out << fmt::format("{},{},{},{},{},{}\n", centre, bin.count, bin.p_c, bin.mean_length,
                         bin.mean_f_n, bin.mean_f_t);
    }
  });
}

}  // namespace cellbreak::compare
