// The microstructural decomposition of the vertical stress, eq:micro_model:
//   sigma^th_yy = Z <f'_n> <l> / (pi <d_cl>^2) * A,
//   A = 1 + sum_k s_k a'_k cos 2 Theta'_k + 1/2 sum_(l,m) a'_l a'_m cos 2 (Theta'_m - Theta'_l),
// with the single terms reported one by one (k in c, l, fn, ft; s = -1/2 for c, l, fn and
// s = +1/2 for ft: substituting eq:f_n with f = f'_n n' - f'_t t' into the stress integral
// gives +, whatever the orientation of t') and the double terms (fn l, fn c, l c) likewise.
// The neglected third-order terms are bounded by (3/8) a'_l a'_c (a'_fn + a'_ft). Beside it,
// the exact granular stress sigma_ij = (1/V) sum f_i l_j (compression > 0).
#pragma once

#include <vector>

#include "cellbreak/compare/anisotropy_tensors.hpp"

namespace cellbreak::compare {

struct MicroStressModel {
  double prefactor = 0;  // Z <f'_n> <l> / (pi <d_cl>^2), Pa
  double single_c = 0;
  double single_l = 0;
  double single_fn = 0;
  double single_ft = 0;
  double double_fn_l = 0;
  double double_fn_c = 0;
  double double_l_c = 0;
  double anisotropy_term = 1;  // A
  double third_order_bound = 0;
  double sigma_yy = 0;  // prefactor * A, Pa
};

// <d_cl> is the equivalent diameter of the mean cell, so that pi <d_cl>^2 / 4 = <V_cl>.
MicroStressModel micro_stress_model(double coordination, double mean_cell_diameter,
                                    const BranchFrameAnisotropies& anisotropies);

// (1/V) sum_c f_ij l (x) over the branches; components xx, xy (symmetrised), yy.
SymmetricTensor2 granular_stress(const std::vector<Branch>& branches, double volume);

}  // namespace cellbreak::compare
