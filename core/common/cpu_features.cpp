#include "common/cpu_features.h"

#include <cstdlib>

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

bool use_avx512_kernels() {
#if defined(__x86_64__)
  static const bool yes = !scalar_forced() && __builtin_cpu_supports("avx512f");
  return yes;
#else
  return false;
#endif
}

}  // namespace vp
