// The branch-frame description of the contact network at the onset of failure (paper §4):
// every cohesive bond becomes a branch (centroid i -> centroid j) with its direction
// Theta' folded into [0, pi), its length l, and its force split into the radial part
// f'_n (along the branch, compression > 0) and the ortho-radial part f'_t, such that the
// force exerted by cell i on cell j is f'_n n' - f'_t t' with t' = n' turned by +90 deg.
// The angular distributions Pc(Theta'), <l>(Theta'), <f'_n>(Theta'), <f'_t>(Theta') are
// binned (bin width settable) and can be written as CSV for the report's figures.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/meshes/result.hpp"

namespace cellbreak::compare {

struct Branch {
  double theta = 0;         // direction of n' in [0, pi), rad
  double length = 0;        // |l|, m
  double f_n = 0;           // radial force, compression > 0, N
  double f_t = 0;           // ortho-radial force, N
  meshes::Vec2 force_on_j;  // force exerted by cell i on cell j, N
  meshes::Vec2 branch;      // centroid i -> centroid j, m
};

// A branch from its vector l (i -> j) and the force f_ij exerted by i on j.
Branch make_branch(meshes::Vec2 branch_vector, meshes::Vec2 force_on_j);

// The branches of the bonds still cohesive (intact or yielding) at the onset of failure.
// A bond's `force` in result.json (version 2, bond_force.hpp) is the force exerted on
// cell j by cell i: it is f_ij as it stands.
std::vector<Branch> cohesive_branches(const meshes::Result& result);
// Every bond that carries a force at the peak (cohesive, or broken and in contact).
std::vector<Branch> loaded_branches(const meshes::Result& result);

struct AngularBin {
  double theta_lo = 0;  // rad
  double theta_hi = 0;
  int count = 0;
  double p_c = 0;          // density per radian over the full circle (1/2pi when isotropic)
  double mean_length = 0;  // NaN in an empty bin
  double mean_f_n = 0;
  double mean_f_t = 0;
};

struct AngularDistribution {
  double bin_width = 0;  // rad
  std::vector<AngularBin> bins;
};

// Bounds on the number of angular bins over 180 deg (widths 45 to 0.1 deg): beyond a few
// thousand bins a run's few thousand branches leave almost every bin empty.
inline constexpr int kMinAngularBins = 4;
inline constexpr int kMaxAngularBins = 1800;

// Throws InputError naming `what` unless bin_width_deg is finite and 180 / bin_width_deg
// is a whole number of kMinAngularBins to kMaxAngularBins bins.
void check_bin_width(const std::string& what, double bin_width_deg);

// Throws InputError on a bin width check_bin_width refuses. Linear in the branches and bins.
AngularDistribution bin_branches(const std::vector<Branch>& branches, double bin_width_deg);

// Columns: theta_deg (bin centre), count, p_c, mean_length, mean_f_n, mean_f_t.
void write_angular_distribution_csv(const AngularDistribution& distribution,
                                    const std::filesystem::path& path);

}  // namespace cellbreak::compare
