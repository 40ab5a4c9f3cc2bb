#include "similarity/registration_kernels.h"

#include <algorithm>

#include "common/cpu_features.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VP_HAVE_AVX2_KERNELS 1
#endif

namespace vp::kernels {

namespace {

// The bound is checked once per block: often enough to stop early, rarely enough to stay cheap.
constexpr std::size_t block = 32;

float nearest_scalar(const float* f, const float* g, const std::uint16_t* map, std::size_t first,
                     std::size_t last, float sum, float give_up_at) {
  for (std::size_t start = first; start < last; start += block) {
    const std::size_t end = std::min(last, start + block);
    float s0 = 0, s1 = 0;
    std::size_t i = start;
    for (; i + 1 < end; i += 2) {
      const float d0 = f[i] - g[map[i]];
      const float d1 = f[i + 1] - g[map[i + 1]];
      s0 += d0 * d0;
      s1 += d1 * d1;
    }
    if (i < end) {
      const float d = f[i] - g[map[i]];
      s0 += d * d;
    }
    sum += s0 + s1;
    if (sum >= give_up_at) return sum;
  }
  return sum;
}

std::size_t pair_scalar(const float* fab, const float* gab, const std::uint16_t* map,
                        std::size_t first, std::size_t last, float& sum_a, float& sum_b,
                        float give_up_a, float give_up_b) {
  // Local sums: the references could alias the values, which would keep the sums in memory.
  float a = sum_a, b = sum_b;
  std::size_t i = first;
  while (i < last) {
    const std::size_t end = std::min(last, i + block);
    for (; i < end; ++i) {
      const float* g = gab + 2 * map[i];
      const float da = fab[2 * i] - g[0], db = fab[2 * i + 1] - g[1];
      a += da * da;
      b += db * db;
    }
    if (a >= give_up_a || b >= give_up_b) break;
  }
  sum_a = a;
  sum_b = b;
  return i;
}

float barycentric_scalar(const float* f, const float* g, const std::uint16_t* map, const float* w,
                         std::size_t stride, std::size_t first, std::size_t last, float sum,
                         float give_up_at) {
  const std::uint16_t *m0 = map, *m1 = map + stride, *m2 = map + 2 * stride;
  const float *w0 = w, *w1 = w + stride, *w2 = w + 2 * stride;
  for (std::size_t start = first; start < last; start += block) {
    const std::size_t end = std::min(last, start + block);
    for (std::size_t i = start; i < end; ++i) {
      const float d = f[i] - (w0[i] * g[m0[i]] + w1[i] * g[m1[i]] + w2[i] * g[m2[i]]);
      sum += d * d;
    }
    if (sum >= give_up_at) return sum;
  }
  return sum;
}

#ifdef VP_HAVE_AVX2_KERNELS

__attribute__((target("avx2,fma"))) float horizontal_sum(__m256 v) {
  const __m128 low = _mm256_castps256_ps128(v), high = _mm256_extractf128_ps(v, 1);
  __m128 s = _mm_add_ps(low, high);
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
  return _mm_cvtss_f32(s);
}

__attribute__((target("avx2,fma"))) __m256i load_indices(const std::uint16_t* p) {
  return _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// g[indices] for eight indices. The gather instruction merges into its destination, so a compiler
// that gives every gather the same destination chains each gather to the previous one (measured:
// 1.6x slower); zeroing the destination first, inside the same asm, makes every gather independent.
__attribute__((target("avx2,fma"))) __m256 gather(const float* g, __m256i indices) {
  __m256 values;
  __m256i mask = _mm256_set1_epi32(-1);
  asm("vxorps %[values], %[values], %[values]\n\t"
      "vgatherdps %[mask], (%[base], %[indices], 4), %[values]"
      : [values] "=&x"(values), [mask] "+&x"(mask)
      : [base] "r"(g), [indices] "x"(indices)
      : "memory");
  return values;
}

// Eight squared differences f[i] - g[map[i]], i in [j, j + 8).
__attribute__((target("avx2,fma"))) __m256 nearest_squares(const float* f, const float* g,
                                                           const std::uint16_t* map,
                                                           std::size_t j) {
  const __m256 d = _mm256_sub_ps(_mm256_loadu_ps(f + j), gather(g, load_indices(map + j)));
  return _mm256_mul_ps(d, d);
}

__attribute__((target("avx2,fma"))) float nearest_avx2(const float* f, const float* g,
                                                       const std::uint16_t* map, std::size_t first,
                                                       std::size_t last, float sum,
                                                       float give_up_at) {
  std::size_t i = first;
  while (i + block <= last) {
    // Two independent accumulators keep two gathers in flight.
    __m256 acc0 = _mm256_setzero_ps(), acc1 = _mm256_setzero_ps();
    for (std::size_t k = 0; k < block; k += 16) {
      acc0 = _mm256_add_ps(acc0, nearest_squares(f, g, map, i + k));
      acc1 = _mm256_add_ps(acc1, nearest_squares(f, g, map, i + k + 8));
    }
    sum += horizontal_sum(_mm256_add_ps(acc0, acc1));
    i += block;
    if (sum >= give_up_at) return sum;
  }
  // The tail (and short prefixes) eight at a time, then one at a time.
  for (; i + 8 <= last; i += 8) sum += horizontal_sum(nearest_squares(f, g, map, i));
  return nearest_scalar(f, g, map, i, last, sum, give_up_at);
}

// gab[2 j], gab[2 j + 1] for four indices j: one 64-bit gather fetches both values of a pair
// (destination zeroed first, as above).
__attribute__((target("avx2,fma"))) __m256 gather_pairs(const float* gab, __m128i indices) {
  __m256d values;
  __m256i mask = _mm256_set1_epi64x(-1);
  asm("vxorpd %[values], %[values], %[values]\n\t"
      "vgatherdpd %[mask], (%[base], %[indices], 8), %[values]"
      : [values] "=&x"(values), [mask] "+&x"(mask)
      : [base] "r"(gab), [indices] "x"(indices)
      : "memory");
  return _mm256_castpd_ps(values);
}

// Squared differences of the four pairs at viewpoints [j, j + 4): a, b, a, b, ...
__attribute__((target("avx2,fma"))) __m256 pair_squares(const float* fab, const float* gab,
                                                        const std::uint16_t* map, std::size_t j) {
  const __m128i indices =
      _mm_cvtepu16_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(map + j)));
  const __m256 d = _mm256_sub_ps(_mm256_loadu_ps(fab + 2 * j), gather_pairs(gab, indices));
  return _mm256_mul_ps(d, d);
}

// Adds the a lanes (even) and the b lanes (odd) of `v` to the two sums.
__attribute__((target("avx2,fma"))) void add_pair_lanes(__m256 v, float& sum_a, float& sum_b) {
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  sum_a += _mm_cvtss_f32(s);
  sum_b += _mm_cvtss_f32(_mm_shuffle_ps(s, s, 1));
}

__attribute__((target("avx2,fma"))) std::size_t pair_avx2(const float* fab, const float* gab,
                                                          const std::uint16_t* map,
                                                          std::size_t first, std::size_t last,
                                                          float& sum_a, float& sum_b,
                                                          float give_up_a, float give_up_b) {
  std::size_t i = first;
  while (i + block <= last) {
    __m256 acc0 = _mm256_setzero_ps(), acc1 = _mm256_setzero_ps();
    for (std::size_t k = 0; k < block; k += 8) {
      acc0 = _mm256_add_ps(acc0, pair_squares(fab, gab, map, i + k));
      acc1 = _mm256_add_ps(acc1, pair_squares(fab, gab, map, i + k + 4));
    }
    add_pair_lanes(_mm256_add_ps(acc0, acc1), sum_a, sum_b);
    i += block;
    if (sum_a >= give_up_a || sum_b >= give_up_b) return i;
  }
  for (; i + 4 <= last; i += 4) add_pair_lanes(pair_squares(fab, gab, map, i), sum_a, sum_b);
  return pair_scalar(fab, gab, map, i, last, sum_a, sum_b, give_up_a, give_up_b);
}

__attribute__((target("avx2,fma"))) float barycentric_avx2(const float* f, const float* g,
                                                           const std::uint16_t* map, const float* w,
                                                           std::size_t stride, std::size_t first,
                                                           std::size_t last, float sum,
                                                           float give_up_at) {
  std::size_t i = first;
  while (i + block <= last) {
    __m256 acc = _mm256_setzero_ps();
    for (std::size_t k = 0; k < block; k += 8) {
      const std::size_t j = i + k;
      __m256 value = _mm256_mul_ps(_mm256_loadu_ps(w + j), gather(g, load_indices(map + j)));
      value = _mm256_fmadd_ps(_mm256_loadu_ps(w + stride + j),
                              gather(g, load_indices(map + stride + j)), value);
      value = _mm256_fmadd_ps(_mm256_loadu_ps(w + 2 * stride + j),
                              gather(g, load_indices(map + 2 * stride + j)), value);
      const __m256 d = _mm256_sub_ps(_mm256_loadu_ps(f + j), value);
      acc = _mm256_fmadd_ps(d, d, acc);
    }
    sum += horizontal_sum(acc);
    i += block;
    if (sum >= give_up_at) return sum;
  }
  return barycentric_scalar(f, g, map, w, stride, i, last, sum, give_up_at);
}

const bool cpu_has_avx2 = use_avx2_kernels();

#endif

}  // namespace

float nearest_squared_distance(const float* f, const float* g, const std::uint16_t* map,
                               std::size_t first, std::size_t last, float sum, float give_up_at) {
#ifdef VP_HAVE_AVX2_KERNELS
  if (cpu_has_avx2) return nearest_avx2(f, g, map, first, last, sum, give_up_at);
#endif
  return nearest_scalar(f, g, map, first, last, sum, give_up_at);
}

std::size_t nearest_squared_distances_pair(const float* fab, const float* gab,
                                           const std::uint16_t* map, std::size_t first,
                                           std::size_t last, float& sum_a, float& sum_b,
                                           float give_up_a, float give_up_b) {
#ifdef VP_HAVE_AVX2_KERNELS
  if (cpu_has_avx2) {
    return pair_avx2(fab, gab, map, first, last, sum_a, sum_b, give_up_a, give_up_b);
  }
#endif
  return pair_scalar(fab, gab, map, first, last, sum_a, sum_b, give_up_a, give_up_b);
}

float barycentric_squared_distance(const float* f, const float* g, const std::uint16_t* map,
                                   const float* w, std::size_t stride, std::size_t first,
                                   std::size_t last, float sum, float give_up_at) {
#ifdef VP_HAVE_AVX2_KERNELS
  if (cpu_has_avx2) return barycentric_avx2(f, g, map, w, stride, first, last, sum, give_up_at);
#endif
  return barycentric_scalar(f, g, map, w, stride, first, last, sum, give_up_at);
}

}  // namespace vp::kernels
