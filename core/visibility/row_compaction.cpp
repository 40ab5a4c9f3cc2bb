#include "visibility/row_compaction.h"

#include <bit>

#include "common/cpu_features.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VP_HAVE_AVX512_KERNELS 1
#endif

namespace vp {

namespace {

// Branch-free: every entry is written at the next free place, which advances only past kept ones.
std::size_t compact_scalar(float* dense, std::size_t begin, std::size_t end, std::uint32_t* indices,
                           float* values, std::size_t k) {
  for (std::size_t i = begin; i < end; ++i) {
    const float value = dense[i];
    indices[k] = static_cast<std::uint32_t>(i);
    values[k] = value;
    k += value > 0.0f;
    dense[i] = 0.0f;
  }
  return k;
}

#ifdef VP_HAVE_AVX512_KERNELS
// Sixteen entries at a time: compress the kept lanes in a register and store all sixteen (the
// register form; the memory form of vcompress is slow on some CPUs).
__attribute__((target("avx512f"))) std::size_t compact_avx512(float* dense, std::size_t begin,
                                                              std::size_t end,
                                                              std::uint32_t* indices,
                                                              float* values) {
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 zero = _mm512_setzero_ps();
  std::size_t k = 0;
  std::size_t i = begin;
  for (; i + 16 <= end; i += 16) {
    const __m512 v = _mm512_loadu_ps(dense + i);
    const __mmask16 keep = _mm512_cmp_ps_mask(v, zero, _CMP_GT_OQ);
    if (keep == 0) continue;  // all zero already
    const __m512i ids = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(i)), lanes);
    _mm512_storeu_si512(indices + k, _mm512_maskz_compress_epi32(keep, ids));
    _mm512_storeu_ps(values + k, _mm512_maskz_compress_ps(keep, v));
    _mm512_storeu_ps(dense + i, zero);
    k += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(keep)));
  }
  return compact_scalar(dense, i, end, indices, values, k);
}
#endif

}  // namespace

std::size_t compact_nonzeros(float* dense, std::size_t begin, std::size_t end,
                             std::uint32_t* indices, float* values) {
#ifdef VP_HAVE_AVX512_KERNELS
  if (use_avx512_kernels()) return compact_avx512(dense, begin, end, indices, values);
#endif
  return compact_scalar(dense, begin, end, indices, values, 0);
}

}  // namespace vp
