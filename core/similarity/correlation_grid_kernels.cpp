#include "similarity/correlation_grid_kernels.h"

#include "common/cpu_features.h"

namespace vp::kernels {

namespace {

// Written once as plain loops over the angle index (unit stride), compiled twice: the compiler
// vectorizes them for the default target and, in the twin, for AVX2 with FMA.
[[gnu::always_inline]] inline void slice_loops(const CorrelationSlice& s) {
  const std::size_t steps = s.steps;
  for (std::size_t m = 0; m < s.rows; ++m) {  // U_m(gamma_c) = sum_n T_mn exp(-i n gamma_c)
    float* __restrict ur = s.u_real + m * steps;
    float* __restrict ui = s.u_imag + m * steps;
    for (std::size_t c = 0; c < steps; ++c) ur[c] = ui[c] = 0;
    for (std::size_t n = 0; n < s.width; ++n) {
      const float a = s.t_real[m * s.width + n], b = s.t_imag[m * s.width + n];
      const float* __restrict cn = s.cos_n + n * steps;
      const float* __restrict sn = s.sin_n + n * steps;
      for (std::size_t c = 0; c < steps; ++c) {
        ur[c] += a * cn[c] + b * sn[c];
        ui[c] += b * cn[c] - a * sn[c];
      }
    }
  }
  for (std::size_t a = 0; a < steps; ++a) {  // C = U_0 + 2 Re sum_{m>0} exp(-i m alpha_a) U_m
    float* __restrict row = s.out + a * steps;
    for (std::size_t c = 0; c < steps; ++c) row[c] = s.u_real[c];
    for (std::size_t m = 1; m < s.rows; ++m) {
      const float cm = 2 * s.cos_m[m * steps + a], sm = 2 * s.sin_m[m * steps + a];
      const float* __restrict ur = s.u_real + m * steps;
      const float* __restrict ui = s.u_imag + m * steps;
      for (std::size_t c = 0; c < steps; ++c) row[c] += cm * ur[c] + sm * ui[c];
    }
  }
}

void slice_default(const CorrelationSlice& s) {
  slice_loops(s);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) void slice_avx2(const CorrelationSlice& s) {
  slice_loops(s);
}
#endif

}  // namespace

void correlation_slice(const CorrelationSlice& slice) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return slice_avx2(slice);
#endif
  slice_default(slice);
}

}  // namespace vp::kernels
