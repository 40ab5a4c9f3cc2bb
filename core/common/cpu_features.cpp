#include "common/cpu_features.h"

#include <cstdlib>

#if defined(__x86_64__)
#include <cpuid.h>
#endif

namespace vp {

namespace {

bool scalar_forced() {
  static const bool forced = std::getenv("VP_SCALAR_KERNELS") != nullptr;
  return forced;
}

}  // namespace

bool use_avx2_kernels() {
#if defined(__x86_64__)
  static const bool yes =
      !scalar_forced() && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
#else
  return false;
#endif
}

bool use_f16c_kernels() {
#if defined(__x86_64__)
  // CPUID leaf 1, ECX bit 29 (Clang's __builtin_cpu_supports does not know "f16c").
  static const bool yes = [] {
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    return use_avx2_kernels() && __get_cpuid(1, &eax, &ebx, &ecx, &edx) != 0 &&
           (ecx & bit_F16C) != 0;
  }();
  return yes;
#else
  return false;
#endif
}

bool use_avx512_kernels() {
#if defined(__x86_64__)
  static const bool yes = !scalar_forced() && __builtin_cpu_supports("avx512f");
  return yes;
#else
  return false;
#endif
}

}  // namespace vp
