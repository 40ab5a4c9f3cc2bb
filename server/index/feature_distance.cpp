#include "index/feature_distance.h"

#include <cstring>

#include "common/cpu_features.h"

namespace vp::server {

namespace {

// Eight and four lanes of floats (GCC's vector extension: one AVX register or two SSE ones, one
// SSE register), loaded by memcpy (unaligned).
using Float8 = float __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));

[[gnu::always_inline]] inline float distance_loops(const float* a, const float* b,
                                                   std::size_t size) {
  Float8 sum = {};
  std::size_t j = 0;
  for (; j + 8 <= size; j += 8) {
    Float8 x, y;
    std::memcpy(&x, a + j, sizeof x);
    std::memcpy(&y, b + j, sizeof y);
    const Float8 gap = x - y;
    sum += gap * gap;
  }
  Float4 half = {sum[0] + sum[4], sum[1] + sum[5], sum[2] + sum[6], sum[3] + sum[7]};
  if (j + 4 <= size) {  // the features' 44 = 5 x 8 + 4
    Float4 x, y;
    std::memcpy(&x, a + j, sizeof x);
    std::memcpy(&y, b + j, sizeof y);
    const Float4 gap = x - y;
    half += gap * gap;
    j += 4;
  }
  float total = (half[0] + half[2]) + (half[1] + half[3]);
  for (; j < size; ++j) total += (a[j] - b[j]) * (a[j] - b[j]);
  return total;
}

float distance_default(const float* a, const float* b, std::size_t size) {
  return distance_loops(a, b, size);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) float distance_avx2(const float* a, const float* b,
                                                        std::size_t size) {
  return distance_loops(a, b, size);
}
#endif

}  // namespace

SquaredDistance squared_distance_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return distance_avx2;
#endif
  return distance_default;
}

}  // namespace vp::server
