#include "index/feature_distance.h"

#include <cmath>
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

// The squared gaps of entries 0.. in eight lanes, as far as whole eights go (j: where they end).
template <typename T>
[[gnu::always_inline]] inline void eight_lanes(const T* a, const T* b, std::size_t size,
                                               std::size_t& j, Float8& sum) {
  sum = Float8{};
  for (j = 0; j + 8 <= size; j += 8) {
    Float8 x, y;
    load(a + j, x);
    load(b + j, y);
    const Float8 gap = x - y;
    sum += gap * gap;
  }
}

template <typename T>
[[gnu::always_inline]] inline float distance_loops(const T* a, const T* b, std::size_t size) {
  Float8 sum;
  std::size_t j = 0;
  eight_lanes(a, b, size, j, sum);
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

// The eight lanes of an interleaved row's squared gaps folded into its blocks' distances: lane t
// holds entries of block t mod blocks only (blocks divides 8).
[[gnu::always_inline]] inline float fold_blocks(const float (&lanes)[8], std::size_t blocks) {
  float total = 0;
  for (std::size_t k = 0; k < blocks; ++k) {
    float sum = 0;
    for (std::size_t t = k; t < 8; t += blocks) sum += lanes[t];
    total += std::sqrt(sum);
  }
  return total;
}

// The squared gaps of entries j.. (j mod 8 = `lane`) added to the lanes of their position mod 8.
template <typename T>
[[gnu::always_inline]] inline void add_tail(const T* a, const T* b, std::size_t j, std::size_t size,
                                            std::size_t lane, float (&lanes)[8]) {
  for (std::size_t t = lane; j < size; ++j, ++t) {
    lanes[t] += (widen(a[j]) - widen(b[j])) * (widen(a[j]) - widen(b[j]));
  }
}

template <typename T>
[[gnu::always_inline]] inline float interleaved_loops(const T* a, const T* b, std::size_t size,
                                                      std::size_t blocks) {
  Float8 sum;
  std::size_t j = 0;
  eight_lanes(a, b, size, j, sum);
  float lanes[8];
  std::memcpy(lanes, &sum, sizeof lanes);
  add_tail(a, b, j, size, 0, lanes);
  return fold_blocks(lanes, blocks);
}

float distance_default(const float* a, const float* b, std::size_t size) {
  return distance_loops(a, b, size);
}

float interleaved_default(const std::uint16_t* a, const std::uint16_t* b, std::size_t size,
                          std::size_t blocks) {
  if (blocks == 1) return distance_loops(a, b, size);
  return interleaved_loops(a, b, size, blocks);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) float distance_avx2(const float* a, const float* b,
                                                        std::size_t size) {
  return distance_loops(a, b, size);
}
#endif

#if defined(__x86_64__) && defined(__GNUC__)
// The squared gaps of binary16 entries 0.. in eight lanes, as far as whole eights go (j: where
// they end), and of the four after them when there are four.
__attribute__((target("avx2,fma,f16c"), always_inline)) inline __m256 f16c_eight_lanes(
    const std::uint16_t* a, const std::uint16_t* b, std::size_t size, std::size_t& j) {
  __m256 sum = _mm256_setzero_ps();
  for (j = 0; j + 8 <= size; j += 8) {
    const __m256 x = _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a + j)));
    const __m256 y = _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(b + j)));
    const __m256 gap = _mm256_sub_ps(x, y);
    sum = _mm256_fmadd_ps(gap, gap, sum);
  }
  return sum;
}
__attribute__((target("avx2,fma,f16c"), always_inline)) inline __m128 f16c_four_lanes(
    const std::uint16_t* a, const std::uint16_t* b, std::size_t j) {
  const __m128 x = _mm_cvtph_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(a + j)));
  const __m128 y = _mm_cvtph_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(b + j)));
  const __m128 gap = _mm_sub_ps(x, y);
  return _mm_mul_ps(gap, gap);
}

__attribute__((target("avx2,fma,f16c"))) float half_distance_f16c(const std::uint16_t* a,
                                                                  const std::uint16_t* b,
                                                                  std::size_t size) {
  std::size_t j = 0;
  const __m256 sum = f16c_eight_lanes(a, b, size, j);
  __m128 half = _mm_add_ps(_mm256_castps256_ps128(sum), _mm256_extractf128_ps(sum, 1));
  if (j + 4 <= size) {  // the features' 44 = 5 x 8 + 4
    half = _mm_add_ps(half, f16c_four_lanes(a, b, j));
    j += 4;
  }
  half = _mm_add_ps(half, _mm_movehl_ps(half, half));
  float total = _mm_cvtss_f32(_mm_add_ss(half, _mm_shuffle_ps(half, half, 1)));
  for (; j < size; ++j) total += (widen(a[j]) - widen(b[j])) * (widen(a[j]) - widen(b[j]));
  return total;
}

__attribute__((target("avx2,fma,f16c"))) float interleaved_f16c(const std::uint16_t* a,
                                                                const std::uint16_t* b,
                                                                std::size_t size,
                                                                std::size_t blocks) {
  if (blocks == 1) return half_distance_f16c(a, b, size);
  std::size_t j = 0;
  float lanes[8];
  _mm256_storeu_ps(lanes, f16c_eight_lanes(a, b, size, j));
  std::size_t lane = 0;
  if (j + 4 <= size) {  // the features' 44 = 5 x 8 + 4: lanes 0..3
    _mm_storeu_ps(lanes, _mm_add_ps(_mm_loadu_ps(lanes), f16c_four_lanes(a, b, j)));
    j += 4;
    lane = 4;
  }
  add_tail(a, b, j, size, lane, lanes);
  if (blocks == 4) {  // the default descriptor's four spheres: one vector sqrt
    const __m128 folded = _mm_sqrt_ps(_mm_add_ps(_mm_loadu_ps(lanes), _mm_loadu_ps(lanes + 4)));
    const __m128 pair = _mm_add_ps(folded, _mm_movehl_ps(folded, folded));
    return _mm_cvtss_f32(_mm_add_ss(pair, _mm_shuffle_ps(pair, pair, 1)));
  }
  return fold_blocks(lanes, blocks);
}

#endif

// sum_j (a_j - b_j)^2 over `size` floats, the kernel for this CPU (chosen once).
using SquaredDistance = float (*)(const float* a, const float* b, std::size_t size);
SquaredDistance squared_distance_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return distance_avx2;
#endif
  return distance_default;
}

}  // namespace

float block_distance(const float* a, const float* b, std::size_t size, std::size_t block) {
  static const SquaredDistance squared = squared_distance_kernel();
  if (block == 0) block = size;
  float total = 0;
  for (std::size_t at = 0; at < size; at += block)
    total += std::sqrt(squared(a + at, b + at, block));
  return total;
}

InterleavedDistance interleaved_distance_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_f16c_kernels()) return interleaved_f16c;
#endif
  return interleaved_default;
}

}  // namespace vp::server
