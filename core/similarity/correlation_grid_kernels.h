#pragma once
// The inner loops of the SO(3) correlation's coarse grid (so3_correlation.cpp), for one beta: from
// T_mn (m = 0..M-1 rows, n = -B..B columns) to C(alpha_a, gamma_c) = Re sum_m w_m exp(-i m alpha_a)
// sum_n T_mn exp(-i n gamma_c). In float: the grid only locates the basins, Newton's method then
// refines in double. An AVX2 + FMA twin is taken when the CPU has it (common/cpu_features.h).
#include <cstddef>

namespace vp::kernels {

struct CorrelationSlice {
  std::size_t rows = 0;           ///< m = 0..rows-1
  std::size_t width = 0;          ///< n = -B..B
  std::size_t steps = 0;          ///< alpha and gamma steps
  const float* t_real = nullptr;  ///< rows x width
  const float* t_imag = nullptr;
  const float* cos_n = nullptr;  ///< width x steps: cos(n gamma_c)
  const float* sin_n = nullptr;
  const float* cos_m = nullptr;  ///< rows x steps: cos(m alpha_a)
  const float* sin_m = nullptr;
  float* u_real = nullptr;  ///< rows x steps, scratch
  float* u_imag = nullptr;
  float* out = nullptr;  ///< steps x steps: C(alpha_a, gamma_c), alpha major
};

void correlation_slice(const CorrelationSlice& slice);

}  // namespace vp::kernels
