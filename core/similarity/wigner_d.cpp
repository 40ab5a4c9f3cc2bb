#include "similarity/wigner_d.h"

#include <array>
#include <cmath>
#include <string>

#include "common/cpu_features.h"
#include "common/error.h"

namespace vp {

namespace {

double log_factorial(int k) {
  return std::lgamma(static_cast<double>(k) + 1.0);
}

// sqrt(binomial(2 l, k)) through logarithms (exact enough for every band we use).
double sqrt_binomial(int two_l, int k) {
  return std::exp(0.5 * (log_factorial(two_l) - log_factorial(k) - log_factorial(two_l - k)));
}

// result[i] = down[i] in[down_index[i]] - up[i] in[up_index[i]]: written once, compiled twice (the
// twin vectorizes the indexed loads with AVX2 gathers).
struct Ladder {
  std::size_t size;
  const double *down, *up;
  const std::size_t *down_index, *up_index;
};

[[gnu::always_inline]] inline void ladder_loop(const Ladder& l, const double* __restrict in,
                                               double* __restrict result) {
  for (std::size_t i = 0; i < l.size; ++i) {
    result[i] = l.down[i] * in[l.down_index[i]] - l.up[i] * in[l.up_index[i]];
  }
}

void ladder_default(const Ladder& l, const double* in, double* result) {
  ladder_loop(l, in, result);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) void ladder_avx2(const Ladder& l, const double* in,
                                                     double* result) {
  ladder_loop(l, in, result);
}
#endif

void ladder(const Ladder& l, const double* in, double* result) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (use_avx2_kernels()) return ladder_avx2(l, in, result);
#endif
  ladder_default(l, in, result);
}

}  // namespace

WignerLayout::WignerLayout(int max_band) : max_band_(max_band) {
  if (max_band < 0 || max_band > largest_band) {
    throw Error(ErrorCode::invalid_argument,
                "Wigner d bands must be in [0, " + std::to_string(largest_band) + "]");
  }
  for (int m = 0; m <= max_band; ++m) {
    for (int n = -max_band; n <= max_band; ++n) {
      columns_.push_back(size_);
      size_ += static_cast<std::size_t>(max_band - first_band(m, n) + 1);
    }
  }
}

WignerDTables::WignerDTables(int max_band) : layout_(max_band) {
  const int big_l = max_band;
  steps_.resize(layout_.size());
  down_.assign(layout_.size(), 0.0);
  up_.assign(layout_.size(), 0.0);
  down_index_.assign(layout_.size(), 0);
  up_index_.assign(layout_.size(), 0);
  entry_column_.assign(layout_.size(), 0);
  entry_m_.assign(layout_.size(), 0.0);
  entry_n_.assign(layout_.size(), 0.0);
  for (int m = 0; m <= big_l; ++m) {
    for (int n = -big_l; n <= big_l; ++n) {
      const int l0 = WignerLayout::first_band(m, n);
      // The seed d^{l0}_mn = coefficient cos(beta/2)^p sin(beta/2)^q (one term of Wigner's sum).
      Column column;
      if (m == l0) {
        column.seed = ((l0 - n) % 2 == 0 ? 1.0 : -1.0) * sqrt_binomial(2 * l0, l0 + n);
        column.cos_power = l0 + n;
        column.sin_power = l0 - n;
      } else if (n == l0) {
        column.seed = sqrt_binomial(2 * l0, l0 + m);
        column.cos_power = l0 + m;
        column.sin_power = l0 - m;
      } else {  // n == -l0
        column.seed = ((l0 + m) % 2 == 0 ? 1.0 : -1.0) * sqrt_binomial(2 * l0, l0 - m);
        column.cos_power = l0 - m;
        column.sin_power = l0 + m;
      }
      columns_.push_back(column);
      for (int l = l0; l <= big_l; ++l) {
        const std::size_t i = layout_.index(l, m, n);
        entry_column_[i] = static_cast<std::uint32_t>(columns_.size() - 1);
        entry_m_[i] = m;
        entry_n_[i] = n;
        if (l > l0) {
          // d^l = A ((cos beta - mn / ((l-1) l)) d^{l-1} - B d^{l-2}), from band k = l - 1.
          const double k = l - 1.0, l1 = l;
          Step& step = steps_[i];
          step.a = l1 * (2.0 * k + 1.0) / std::sqrt((l1 * l1 - m * m) * (l1 * l1 - n * n));
          step.b =
              k == 0 ? 0.0 : std::sqrt((k * k - m * m) * (k * k - n * n)) / (k * (2.0 * k + 1.0));
          step.c = k == 0 ? 0.0 : 1.0 * m * n / (k * l1);
        }
        if (n > -l) {
          down_[i] = 0.5 * std::sqrt(1.0 * (l + n) * (l - n + 1));
          down_index_[i] = layout_.index(l, m, n - 1);
        }
        if (n < l) {
          up_[i] = 0.5 * std::sqrt(1.0 * (l - n) * (l + n + 1));
          up_index_[i] = layout_.index(l, m, n + 1);
        }
      }
    }
  }
}

void WignerDTables::evaluate(double beta, WignerD& out, bool derivatives) const {
  const int big_l = layout_.max_band();
  const std::size_t size = layout_.size();
  out.value.resize(size);
  std::array<double, 2 * WignerLayout::largest_band + 1> cos_powers, sin_powers;
  const double c = std::cos(beta / 2), s = std::sin(beta / 2), cos_beta = c * c - s * s;
  cos_powers[0] = sin_powers[0] = 1;
  for (std::size_t k = 1; k <= static_cast<std::size_t>(2 * big_l); ++k) {
    cos_powers[k] = cos_powers[k - 1] * c;
    sin_powers[k] = sin_powers[k - 1] * s;
  }
  std::size_t column_number = 0;
  for (int m = 0; m <= big_l; ++m) {
    for (int n = -big_l; n <= big_l; ++n, ++column_number) {
      const Column& column = columns_[column_number];
      const std::size_t first = layout_.column(m, n);
      const std::size_t last =
          first + static_cast<std::size_t>(big_l - WignerLayout::first_band(m, n));
      double previous = 0;
      double current = column.seed * cos_powers[static_cast<std::size_t>(column.cos_power)] *
                       sin_powers[static_cast<std::size_t>(column.sin_power)];
      out.value[first] = current;
      for (std::size_t i = first + 1; i <= last; ++i) {
        const Step& step = steps_[i];
        const double next = step.a * ((cos_beta - step.c) * current - step.b * previous);
        previous = current;
        current = next;
        out.value[i] = current;
      }
    }
  }
  if (!derivatives) return;
  // d' = L(n) d_{m,n-1} - L(-n) d_{m,n+1} with L(n) = sqrt((l+n)(l-n+1)) / 2; d'' likewise of d'.
  const Ladder steps{size, down_.data(), up_.data(), down_index_.data(), up_index_.data()};
  out.first.resize(size);
  out.second.resize(size);
  ladder(steps, out.value.data(), out.first.data());
  ladder(steps, out.first.data(), out.second.data());
}

double wigner_d_formula(int l, int m, int n, double beta) {
  // d^l_mn = sum_k (-1)^(m-n+k) sqrt((l+m)!(l-m)!(l+n)!(l-n)!) /
  //          ((l+n-k)! k! (m-n+k)! (l-m-k)!) cos(beta/2)^(2l+n-m-2k) sin(beta/2)^(m-n+2k)
  const double c = std::cos(beta / 2), s = std::sin(beta / 2);
  const double root = 0.5 * (log_factorial(l + m) + log_factorial(l - m) + log_factorial(l + n) +
                             log_factorial(l - n));
  double sum = 0;
  for (int k = std::max(0, n - m); k <= std::min(l + n, l - m); ++k) {
    const double magnitude = std::exp(root - log_factorial(l + n - k) - log_factorial(k) -
                                      log_factorial(m - n + k) - log_factorial(l - m - k));
    const double sign = (m - n + k) % 2 == 0 ? 1.0 : -1.0;
    sum += sign * magnitude * std::pow(c, 2 * l + n - m - 2 * k) * std::pow(s, m - n + 2 * k);
  }
  return sum;
}

}  // namespace vp
