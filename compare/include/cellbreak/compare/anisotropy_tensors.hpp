// Second-order anisotropies of the branch-frame distributions (paper §4): the fabric
// tensor F = <n' (x) n'> (eq:fabric) gives a'_c = 2 (F1 - F2) and Theta'_c; the branch
// length tensor H^l and the radial force tensor H^fn, integrals over [0, pi) of the binned
// conditional means <l>(Theta'), <f'_n>(Theta') times n' (x) n' (normalised by 1/pi, so
// tr H = the direction-averaged mean), give a' = 2 (H1 - H2) / (H1 + H2) and the major
// direction; the ortho-radial tensor H^ft = (1/pi) int <f'_t> n' (x) t' gives
// a'_ft = 2 (H1 - H2) / tr H^fn. These are the estimators of the Fourier forms eq:P_c,
// eq:ell_n and eq:f_n.
#pragma once

#include <vector>

#include "cellbreak/compare/branch_frame.hpp"

namespace cellbreak::compare {

struct SymmetricTensor2 {
  double xx = 0;
  double xy = 0;
  double yy = 0;
};

struct Eigen2 {
  double major = 0;            // larger eigenvalue
  double minor = 0;            // smaller eigenvalue
  double major_direction = 0;  // rad, in [0, pi)
};
Eigen2 eigen_decomposition(const SymmetricTensor2& tensor);

// An anisotropy level and its preferred direction (rad, in [0, pi)).
struct Anisotropy {
  double a = 0;
  double direction = 0;
};

struct BranchFrameAnisotropies {
  SymmetricTensor2 fabric;
  SymmetricTensor2 length_tensor;
  SymmetricTensor2 normal_force_tensor;
  SymmetricTensor2 tangential_force_tensor;  // symmetric part of (1/pi) int <f't> n (x) t
  Anisotropy contacts;                       // a'_c, Theta'_c
  Anisotropy length;                         // a'_l, Theta'_l
  Anisotropy normal_force;                   // a'_fn, Theta'_fn
  Anisotropy tangential_force;               // a'_ft, Theta'_ft
  double mean_length = 0;                    // <l> = tr H^l, m
  double mean_f_n = 0;                       // <f'_n> = tr H^fn, N
};

SymmetricTensor2 fabric_tensor(const std::vector<Branch>& branches);

// Tensors of the binned conditional means; empty bins take the value interpolated
// linearly (periodically) between their nearest non-empty neighbours.
BranchFrameAnisotropies branch_frame_anisotropies(const std::vector<Branch>& branches,
                                                  const AngularDistribution& distribution);

}  // namespace cellbreak::compare
