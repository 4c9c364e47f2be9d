// The NLGS's innermost loops (the Gauss-Seidel sweep, the conjugate move) are compiled twice:
// for the x86-64 baseline, and for AVX2, whose three-operand (VEX) instructions spare the sweep
// the register copies that two-operand SSE needs (95 of its 596 instructions); the caller picks
// at run time from what the CPU has. The AVX2 copy has no fused multiply-add (the "avx2" target
// does not enable FMA, and the compiler reorders no floating-point operation without
// -ffast-math), so both copies round every operation alike and give the same bits; a test
// compares whole runs.
// Not AVX-512F: it has fused multiply-adds of its own, and GCC 12 fused a multiply-subtract
// pair of the sweep into one (vfmaddsub) even under -ffp-contract=off, which changed the bits.
// Figures: docs/measurements.md, "the sweep compiled for AVX2".
#pragma once

namespace cellbreak::dem {

#if defined(__x86_64__) && defined(__GNUC__)
#define CELLBREAK_TARGET_AVX2 [[gnu::target("avx2")]]

// AVX2 usable: the CPU has it and the operating system saves its registers (libgcc checks
// both), asked once per process.
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#else
#define CELLBREAK_TARGET_AVX2

inline bool cpu_has_avx2() {
  return false;
}
#endif

}  // namespace cellbreak::dem
