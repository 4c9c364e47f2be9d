#include "cellbreak/compare/micro_stress_model.hpp"

#include <cmath>
#include <numbers>

namespace cellbreak::compare {

MicroStressModel micro_stress_model(double coordination, double mean_cell_diameter,
                                    const BranchFrameAnisotropies& an) {
  MicroStressModel m;
  m.prefactor = coordination * an.mean_f_n * an.mean_length /
                (std::numbers::pi * mean_cell_diameter * mean_cell_diameter);
  const auto single = [](const Anisotropy& a) { return a.a * std::cos(2.0 * a.direction); };
  const auto pair = [](const Anisotropy& l, const Anisotropy& k) {
    return 0.5 * l.a * k.a * std::cos(2.0 * (k.direction - l.direction));
  };
  m.single_c = -0.5 * single(an.contacts);
  m.single_l = -0.5 * single(an.length);
  m.single_fn = -0.5 * single(an.normal_force);
  m.single_ft = +0.5 * single(an.tangential_force);
  m.double_fn_l = pair(an.normal_force, an.length);
  m.double_fn_c = pair(an.normal_force, an.contacts);
  m.double_l_c = pair(an.length, an.contacts);
  m.anisotropy_term = 1.0 + m.single_c + m.single_l + m.single_fn + m.single_ft + m.double_fn_l +
                      m.double_fn_c + m.double_l_c;
  m.third_order_bound =
      0.375 * an.length.a * an.contacts.a * (an.normal_force.a + an.tangential_force.a);
  m.sigma_yy = m.prefactor * m.anisotropy_term;
  return m;
}

SymmetricTensor2 granular_stress(const std::vector<Branch>& branches, double volume) {
  SymmetricTensor2 s;
  for (const auto& b : branches) {
    s.xx += b.force_on_j.x * b.branch.x;
    s.xy += 0.5 * (b.force_on_j.x * b.branch.y + b.force_on_j.y * b.branch.x);
    s.yy += b.force_on_j.y * b.branch.y;
  }
  s.xx /= volume;
  s.xy /= volume;
  s.yy /= volume;
  return s;
}

}  // namespace cellbreak::compare
