#pragma once
// The inner loops of the SO(3) correlation (so3_correlation.cpp): the coarse grid for one beta,
// from T_mn (m = 0..M-1 rows, n = -B..B columns) to C(alpha_a, gamma_c) = Re sum_m w_m exp(-i m
// alpha_a) sum_n T_mn exp(-i n gamma_c), in float (the grid only locates the basins); and the sums
// that give C and its derivatives at one rotation for Newton's method, in double. An AVX2 + FMA
// twin of each is taken when the CPU has it (common/cpu_features.h).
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

/// The sums over the entries i of a Wigner layout that give C and its derivatives in the Euler
/// angles (so3_correlation.cpp): with a_i + i b_i = K_i w_m exp(-i (m alpha + n gamma)) (given by
/// its parts a, b) and d, d', d'' the d-matrix entries and their beta derivatives,
///   sums = {sum d a, sum m d b, sum d' a, sum n d b, -sum m^2 d a, sum m d' b, -sum m n d a,
///           sum d'' a, sum n d' b, -sum n^2 d a}
/// (C, its gradient, its Hessian aa, ab, ag, bb, bg, gg). In double, in any order of summation.
struct DerivativeTerms {
  std::size_t size = 0;
  const double* a = nullptr;
  const double* b = nullptr;
  const double* d = nullptr;
  const double* d1 = nullptr;
  const double* d2 = nullptr;
  const double* m = nullptr;
  const double* n = nullptr;
};

void derivative_sums(const DerivativeTerms& terms, double* sums);

}  // namespace vp::kernels
