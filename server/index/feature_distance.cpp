#include "index/feature_distance.h"

#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "common/cpu_features.h"
#include "index/half_float.h"

namespace vp::server {

namespace {

// Lanes of floats from floats or from halves (half_to_float has no branches: the loads vectorize).
[[gnu::always_inline]] inline float widen(std::uint16_t h) {
  return half_to_float(h);
}
[[gnu::always_inline]] inline float widen(float x) {
  return x;
}

// Eight and four lanes of floats (GCC's vector extension: one AVX register or two SSE ones, one
// SSE register), loaded by memcpy (unaligned) from floats or widened from halves.
using Float8 = float __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));

// (An out-parameter: a 32-byte vector returned by value would change the ABI without AVX.)
template <typename Lanes, typename T>
[[gnu::always_inline]] inline void load(const T* p, Lanes& out) {
  constexpr std::size_t n = sizeof(Lanes) / sizeof(float);
  float values[n];
  for (std::size_t t = 0; t < n; ++t) values[t] = widen(p[t]);
  std::memcpy(&out, values, sizeof out);
}

template <typename T>
[[gnu::always_inline]] inline float distance_loops(const T* a, const T* b, std::size_t size) {
  Float8 sum = {};
  std::size_t j = 0;
  for (; j + 8 <= size; j += 8) {
    Float8 x, y;
    load(a + j, x);
    load(b + j, y);
    const Float8 gap = x - y;
    sum += gap * gap;
  }
  Float4 half = {sum[0] + sum[4], sum[1] + sum[5], sum[2] + sum[6], sum[3] + sum[7]};
  if (j + 4 <= size) {  // the features' 44 = 5 x 8 + 4
    Float4 x, y;
    load(a + j, x);
    load(b + j, y);
    const Float4 gap = x - y;
    half += gap * gap;
    j += 4;
  }
  float total = (half[0] + half[2]) + (half[1] + half[3]);
  for (; j < size; ++j) total += (widen(a[j]) - widen(b[j])) * (widen(a[j]) - widen(b[j]));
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

float half_distance_default(const std::uint16_t* a, const std::uint16_t* b, std::size_t size) {
  return distance_loops(a, b, size);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma,f16c"))) float half_distance_f16c(const std::uint16_t* a,
                                                                  const std::uint16_t* b,
                                                                  std::size_t size) {
  __m256 sum = _mm256_setzero_ps();
  std::size_t j = 0;
  for (; j + 8 <= size; j += 8) {
    const __m256 x = _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a + j)));
    const __m256 y = _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(b + j)));
    const __m256 gap = _mm256_sub_ps(x, y);
    sum = _mm256_fmadd_ps(gap, gap, sum);
  }
  __m128 half = _mm_add_ps(_mm256_castps256_ps128(sum), _mm256_extractf128_ps(sum, 1));
  if (j + 4 <= size) {  // the features' 44 = 5 x 8 + 4
    const __m128 x = _mm_cvtph_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(a + j)));
    const __m128 y = _mm_cvtph_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(b + j)));
    const __m128 gap = _mm_sub_ps(x, y);
    half = _mm_fmadd_ps(gap, gap, half);
    j += 4;
  }
  half = _mm_add_ps(half, _mm_movehl_ps(half, half));
  float total = _mm_cvtss_f32(_mm_add_ss(half, _mm_shuffle_ps(half, half, 1)));
  for (; j < size; ++j) total += (widen(a[j]) - widen(b[j])) * (widen(a[j]) - widen(b[j]));
  return total;
}
#endif

}  // namespace

HalfSquaredDistance half_squared_distance_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_f16c_kernels()) return half_distance_f16c;
#endif
  return half_distance_default;
}

SquaredDistance squared_distance_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return distance_avx2;
#endif
  return distance_default;
}

}  // namespace vp::server
