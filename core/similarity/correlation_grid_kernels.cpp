#include "similarity/correlation_grid_kernels.h"

#include <algorithm>
#include <cstring>

#include "common/cpu_features.h"

namespace vp::kernels {

namespace {

// Runs body(c) for c = 0..steps-1. A short loop of a trip count known at compile time is kept a
// loop (GCC would unroll it completely first, and then not vectorize it).
template <std::size_t Steps, typename Body>
[[gnu::always_inline]] inline void over_steps(std::size_t steps, Body body) {
  if constexpr (Steps != 0 && Steps < 16) {
#pragma GCC unroll 1
    for (std::size_t c = 0; c < steps; ++c) body(c);
  } else {
    for (std::size_t c = 0; c < steps; ++c) body(c);
  }
}

// Written once as plain loops over the angle index (unit stride), compiled twice: the compiler
// vectorizes them for the default target and, in the twin, for AVX2 with FMA. Rows, Width and
// Steps, when not 0, fix those sizes at compile time (no loop remainders tested at run time).
template <std::size_t Rows = 0, std::size_t Width = 0, std::size_t Steps = 0>
[[gnu::always_inline]] inline void slice_loops(const CorrelationSlice& s) {
  const std::size_t rows = Rows != 0 ? Rows : s.rows;
  const std::size_t width = Width != 0 ? Width : s.width;
  const std::size_t steps = Steps != 0 ? Steps : s.steps;
  for (std::size_t m = 0; m < rows; ++m) {  // U_m(gamma_c) = sum_n T_mn exp(-i n gamma_c)
    float* __restrict ur = s.u_real + m * steps;
    float* __restrict ui = s.u_imag + m * steps;
    for (std::size_t c = 0; c < steps; ++c) ur[c] = ui[c] = 0;
    for (std::size_t n = 0; n < width; ++n) {
      const float a = s.t_real[m * width + n], b = s.t_imag[m * width + n];
      const float* __restrict cn = s.cos_n + n * steps;
      const float* __restrict sn = s.sin_n + n * steps;
      over_steps<Steps>(steps, [&](std::size_t c) {
        ur[c] += a * cn[c] + b * sn[c];
        ui[c] += b * cn[c] - a * sn[c];
      });
    }
  }
  for (std::size_t a = 0; a < steps; ++a) {  // C = U_0 + 2 Re sum_{m>0} exp(-i m alpha_a) U_m
    float* __restrict row = s.out + a * steps;
    for (std::size_t c = 0; c < steps; ++c) row[c] = s.u_real[c];
    for (std::size_t m = 1; m < rows; ++m) {
      const float cm = 2 * s.cos_m[m * steps + a], sm = 2 * s.sin_m[m * steps + a];
      const float* __restrict ur = s.u_real + m * steps;
      const float* __restrict ui = s.u_imag + m * steps;
      over_steps<Steps>(steps, [&](std::size_t c) { row[c] += cm * ur[c] + sm * ui[c]; });
    }
  }
}

// The grids of the SO(3) search's defaults fixed (low-band bound: band 4 on 12 steps; registration:
// band 8 on 40), any other at run time.
[[gnu::always_inline]] inline void dispatch(const CorrelationSlice& s) {
  if (s.rows == 5 && s.width == 9 && s.steps == 12) return slice_loops<5, 9, 12>(s);
  if (s.rows == 9 && s.width == 17 && s.steps == 40) return slice_loops<9, 17, 40>(s);
  slice_loops(s);
}

// Four lanes of doubles (GCC's vector extension: one AVX register in the twin, two SSE ones
// otherwise): the sums run in four partial sums per term without shuffles.
using Double4 = double __attribute__((vector_size(32)));

[[gnu::always_inline]] inline void derivative_loops(const DerivativeTerms& t, double* sums) {
  constexpr std::size_t terms = 10;
  Double4 part[terms] = {};
  // Four entries from i on (loaded by memcpy, unaligned; no helper returns a vector: that ABI
  // differs between the twins).
  auto add_four = [&part](const DerivativeTerms& in, std::size_t i) {
    Double4 a, b, d, d1, d2, m, n;
    std::memcpy(&a, in.a + i, sizeof a);
    std::memcpy(&b, in.b + i, sizeof b);
    std::memcpy(&d, in.d + i, sizeof d);
    std::memcpy(&d1, in.d1 + i, sizeof d1);
    std::memcpy(&d2, in.d2 + i, sizeof d2);
    std::memcpy(&m, in.m + i, sizeof m);
    std::memcpy(&n, in.n + i, sizeof n);
    const Double4 re = d * a, im = d * b, re1 = d1 * a, im1 = d1 * b;
    part[0] += re;
    part[1] += m * im;
    part[2] += re1;
    part[3] += n * im;
    part[4] -= m * m * re;
    part[5] += m * im1;
    part[6] -= m * n * re;
    part[7] += d2 * a;
    part[8] += n * im1;
    part[9] -= n * n * re;
  };
  std::size_t i = 0;
  for (; i + 4 <= t.size; i += 4) add_four(t, i);
  if (i < t.size) {  // the last one to three entries, padded with zeros (every term has a or b)
    double tail[7][4] = {};
    const double* from[7] = {t.a, t.b, t.d, t.d1, t.d2, t.m, t.n};
    for (std::size_t k = 0; k < 7; ++k) std::copy(from[k] + i, from[k] + t.size, tail[k]);
    add_four({4, tail[0], tail[1], tail[2], tail[3], tail[4], tail[5], tail[6]}, 0);
  }
  for (std::size_t k = 0; k < terms; ++k) {
    sums[k] = (part[k][0] + part[k][1]) + (part[k][2] + part[k][3]);
  }
}

void derivatives_default(const DerivativeTerms& t, double* sums) {
  derivative_loops(t, sums);
}

void slice_default(const CorrelationSlice& s) {
  dispatch(s);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) void slice_avx2(const CorrelationSlice& s) {
  dispatch(s);
}

__attribute__((target("avx2,fma"))) void derivatives_avx2(const DerivativeTerms& t, double* sums) {
  derivative_loops(t, sums);
}
#endif

}  // namespace

void correlation_slice(const CorrelationSlice& slice) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return slice_avx2(slice);
#endif
  slice_default(slice);
}

void derivative_sums(const DerivativeTerms& terms, double* sums) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return derivatives_avx2(terms, sums);
#endif
  derivatives_default(terms, sums);
}

}  // namespace vp::kernels
