// A cache line asked for ahead of a write. On x86 with PREFETCHW (AMD since the K8, Intel since
// Broadwell; cpuid says so, once per process) the line arrives owned, so the first write does
// not pay a second trip to the core that wrote it last; elsewhere the compiler's prefetch. Used
// where the DEM writes lines another core's sweep has just left in its cache (the bodies a
// chunk shares with another, sweep_chunks.cpp).
#pragma once

#if defined(__x86_64__)
#include <cpuid.h>
#endif

namespace cellbreak::dem {

inline void prefetch_for_write(const void* p) {
#if defined(__x86_64__)
  static const bool exclusive = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & (1u << 8)) != 0;
  }();
  if (exclusive) {
    asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));
    return;
  }
#endif
  __builtin_prefetch(p, 1, 3);
}

}  // namespace cellbreak::dem
