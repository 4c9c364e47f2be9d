// The measured strengths of the DEM test samples, pinned beside the physics ranges of the tests,
// so that a number that moves fails a test and widening one is a reviewed decision here.
//
// Each pin is the value the code gives today (bit-reproducible on one machine) with a relative
// tolerance from that configuration's measured solver-path spread: the largest shift of sigma_c/Cn
// under three changes of the path that leave the physics alone, the sweep order reversed (within
// each part and the tail), the NLGS tolerance divided by ten (1e-6) and a fixed load increment
// (--max-load-increment 0), rounded up. A change of the code that stays on the same path keeps
// the bits; one that moves the number by more than those perturbations do is a change of the
// answer. Figures and commands: docs/measurements.md, "Strength pins". Header-only, tests only.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

namespace cellbreak::dem::pins {

struct StrengthPin {
  const char* what;
  double sigma_c_over_cn;  // measured
  double tolerance;        // relative, from the measured spread below
};

// eta = 1, configuration 0, N0 = 100 (the generator's defaults), plateau law.
// h = 1e-7 s, load increment 4e-4 Cn d (test_brazilian.cpp). Spread: reversed +2.22 %,
// tolerance/10 +2.23 %, fixed increment -0.00 %.
inline constexpr StrengthPin kPlateauEta1Coarse{"plateau, eta 1, 4e-4 Cn d", 1.445675, 0.025};
// The same at the sample's defaults (1e-4 Cn d, adaptive). Spread: reversed +2.07 %,
// tolerance/10 +2.10 %, fixed increment +2.07 %.
inline constexpr StrengthPin kPlateauEta1{"plateau, eta 1", 1.445732, 0.025};
// Variants of that run, each with the spread of the run above (same sample and law; not
// measured on their own): the fixed increment 1e-4, the build-order sweep (1 stream), no hold,
// and a fixed increment of 3e-5 Cn d.
inline constexpr StrengthPin kPlateauEta1Fixed{"plateau, eta 1, fixed 1e-4", 1.475621, 0.025};
inline constexpr StrengthPin kPlateauEta1BuildOrder{"plateau, eta 1, 1 stream", 1.475876, 0.025};
inline constexpr StrengthPin kPlateauEta1NoHold{"plateau, eta 1, no hold", 1.224195, 0.025};
inline constexpr StrengthPin kPlateauEta1Slow{"plateau, eta 1, fixed 3e-5", 1.457853, 0.025};
// eta = 4, configuration 0, plateau, defaults. Spread: reversed +0.01 %, tolerance/10 +0.02 %,
// fixed increment +0.04 %. The build order (1 stream) with the same tolerance.
inline constexpr StrengthPin kPlateauEta4{"plateau, eta 4", 0.700443, 0.001};
inline constexpr StrengthPin kPlateauEta4BuildOrder{"plateau, eta 4, 1 stream", 0.700383, 0.001};
// eta = 3, theta = 90, 30 Lloyd iterations, plateau, defaults. Spread: reversed +0.67 %,
// tolerance/10 +0.29 %, fixed increment -0.42 %.
inline constexpr StrengthPin kPlateauEta3Theta90{"plateau, eta 3, theta 90", 3.876155, 0.01};
// eta = 1, configuration 0, mohr-brittle, 4e-4 Cn d. Spread: reversed +15.8 %,
// tolerance/10 +8.8 %, fixed increment +4.2 %.
inline constexpr StrengthPin kMohrEta1Coarse{"mohr-brittle, eta 1, 4e-4 Cn d", 0.192896, 0.16};
// The same at the sample's defaults. Spread: reversed -0.87 %, tolerance/10 -6.6 %, fixed
// increment +2.2 %. The fixed increment's own value pinned with the same tolerance.
inline constexpr StrengthPin kMohrEta1{"mohr-brittle, eta 1", 0.213236, 0.07};
inline constexpr StrengthPin kMohrEta1Fixed{"mohr-brittle, eta 1, fixed 1e-4", 0.217883, 0.07};
// eta = 1, configuration 1, mohr-brittle, defaults. Spread: reversed +59.5 %, tolerance/10
// +37.9 %, fixed increment +271 % (0.869: a split after 13 657 steps, 91 bonds broken by the
// peak, against 619 steps and 47). That spread is wider than the physics range of
// test_failure.cpp, [0.1, 0.4]; the pin takes the other two, 60 %, and the range stays the
// tighter check for this configuration.
inline constexpr StrengthPin kMohrEta1Config1{"mohr-brittle, eta 1, config 1", 0.234308, 0.60};

inline void expect_pinned(double sigma_c_over_cn, const StrengthPin& pin) {
  EXPECT_NEAR(sigma_c_over_cn / pin.sigma_c_over_cn, 1.0, pin.tolerance)
      << pin.what << ": sigma_c/Cn " << sigma_c_over_cn << ", pinned " << pin.sigma_c_over_cn
      << " within " << 100 * pin.tolerance << " % (tests/dem/strength_pins.hpp)";
}

}  // namespace cellbreak::dem::pins
